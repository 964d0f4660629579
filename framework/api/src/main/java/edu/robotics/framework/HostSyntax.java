package edu.robotics.framework;

import java.util.regex.Pattern;

/**
 * The syntax of a host in a configuration value: an IPv4 address in dotted-quad form, an IPv6
 * address (in brackets or not, with an optional {@code %zone}), or a host name of RFC 1123 labels
 * (letters, digits and hyphens, 1 to 63 characters, not beginning or ending with a hyphen; 253 in
 * all). Only the text is checked: whether a name resolves is for the network to say at run time.
 * Written by hand because the JDK's parser ({@link java.net.InetAddress#getByName}) falls back to a
 * DNS lookup for anything that is not a literal. Since API 1.1.
 */
public final class HostSyntax {
    private static final Pattern LABEL = Pattern.compile("[A-Za-z0-9]([A-Za-z0-9-]{0,61}[A-Za-z0-9])?");
    private static final Pattern DIGITS_AND_DOTS = Pattern.compile("[0-9.]+");
    private static final Pattern HEX_GROUP = Pattern.compile("[0-9A-Fa-f]{1,4}");

    /** Checks host syntax for {@link ParameterDeclarations#check}. */
    public static final ValueCheck CHECK = HostSyntax::problem;

    private HostSyntax() {
    }

    /** Whether {@code host} is an IPv4 or IPv6 literal or a host name. */
    public static boolean valid(String host) {
        return problem(host) == null;
    }

    /** Null when {@code host} is a valid host, else what is wrong with it. */
    public static String problem(String host) {
        if (host == null || host.isEmpty()) {
            return "empty host: expected an IP address or a host name";
        }
        if (host.startsWith("[") || host.contains(":")) {
            String literal = host.startsWith("[") && host.endsWith("]") ? host.substring(1, host.length() - 1) : host;
            if (host.startsWith("[") != host.endsWith("]") || !ipv6(literal)) {
                return "'" + host + "' is not an IPv6 address (e.g. ::1 or [fe80::1%eth0])";
            }
            return null;
        }
        if (DIGITS_AND_DOTS.matcher(host).matches()) {
            return ipv4(host) ? null : "'" + host + "' is not an IPv4 address (four numbers 0-255, e.g. 127.0.0.1)";
        }
        String name = host.endsWith(".") ? host.substring(0, host.length() - 1) : host;
        if (name.length() > 253) {
            return "'" + host + "' is longer than a host name may be (253 characters)";
        }
        for (String label : name.split("\\.", -1)) {
            if (!LABEL.matcher(label).matches()) {
                return "'" + host + "' is not a host name: its parts (between dots) are 1-63 letters, digits or"
                        + " hyphens, not beginning or ending with a hyphen";
            }
        }
        return null;
    }

    private static boolean ipv4(String s) {
        String[] parts = s.split("\\.", -1);
        if (parts.length != 4) {
            return false;
        }
        for (String p : parts) {
            if (p.isEmpty() || p.length() > 3 || Integer.parseInt(p) > 255) {
                return false;
            }
        }
        return true;
    }

    private static boolean ipv6(String s) {
        int zone = s.indexOf('%');
        if (zone >= 0) {
            String id = s.substring(zone + 1);
            if (id.isEmpty() || !id.chars().allMatch(c -> Character.isLetterOrDigit(c) || c == '.' || c == '_' || c == '-')) {
                return false;
            }
            s = s.substring(0, zone);
        }
        int gap = s.indexOf("::");
        if (gap >= 0 && s.indexOf("::", gap + 1) >= 0) {
            return false;
        }
        String[] head = gap >= 0 ? split(s.substring(0, gap)) : split(s);
        String[] tail = gap >= 0 ? split(s.substring(gap + 2)) : new String[0];
        int groups = 0;
        String[][] halves = {head, tail};
        for (int h = 0; h < 2; h++) {
            String[] half = halves[h];
            for (int i = 0; i < half.length; i++) {
                boolean last = h == (gap >= 0 ? 1 : 0) && i == half.length - 1;
                if (last && half[i].contains(".")) {
                    if (!ipv4(half[i])) {
                        return false;
                    }
                    groups += 2; // an embedded IPv4 address fills the last two groups
                } else if (HEX_GROUP.matcher(half[i]).matches()) {
                    groups++;
                } else {
                    return false;
                }
            }
        }
        return gap >= 0 ? groups <= 7 : groups == 8;
    }

    private static String[] split(String s) {
        return s.isEmpty() ? new String[0] : s.split(":", -1);
    }
}
