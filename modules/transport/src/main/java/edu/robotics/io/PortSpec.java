package edu.robotics.io;

import edu.robotics.framework.HostSyntax;
import java.util.Objects;

/**
 * A parsed port string: {@code tcp://host:port} for a TCP connection, anything else a serial device
 * path ({@code /dev/ttyUSB0}, {@code /dev/pts/3}, a symlink to a pty, {@code COM3}). The host must be
 * an IP address (IPv6 in brackets) or a host name ({@link HostSyntax}); whether it resolves is found
 * out when the link is opened.
 *
 * @param text   the original text
 * @param tcp    whether it names a TCP endpoint
 * @param host   TCP host (null for serial)
 * @param port   TCP port (0 for serial)
 * @param device serial device path (null for TCP)
 */
public record PortSpec(String text, boolean tcp, String host, int port, String device) {

    /**
     * Parses a port string.
     *
     * @throws IllegalArgumentException with a message saying what would be valid
     */
    public static PortSpec parse(String text) {
        Objects.requireNonNull(text, "port");
        String t = text.trim();
        if (t.isEmpty()) {
            throw new IllegalArgumentException("empty port: expected a serial device path or tcp://host:port");
        }
        if (t.regionMatches(true, 0, "tcp://", 0, 6)) {
            String rest = t.substring(6);
            int colon = rest.lastIndexOf(':');
            if (colon <= 0 || colon == rest.length() - 1) {
                throw new IllegalArgumentException("'" + text + "' lacks host or port: expected tcp://host:port");
            }
            String host = rest.substring(0, colon);
            boolean bracketed = host.startsWith("[") && host.endsWith("]");
            if (!bracketed && host.contains(":")) {
                throw new IllegalArgumentException("'" + text + "': write an IPv6 address in brackets:"
                        + " tcp://[::1]:8101");
            }
            String hostProblem = HostSyntax.problem(host);
            if (hostProblem != null) {
                throw new IllegalArgumentException("'" + text + "' has a bad host: " + hostProblem);
            }
            if (bracketed) {
                host = host.substring(1, host.length() - 1);
            }
            int port;
            try {
                port = Integer.parseInt(rest.substring(colon + 1));
            } catch (NumberFormatException e) {
                throw new IllegalArgumentException("'" + text + "' has a bad port number: expected 1-65535");
            }
            if (port < 1 || port > 65535) {
                throw new IllegalArgumentException("'" + text + "' has port " + port + ": expected 1-65535");
            }
            return new PortSpec(t, true, host, port, null);
        }
        if (t.contains("://")) {
            throw new IllegalArgumentException("'" + text + "': only tcp:// URLs or serial device paths are supported");
        }
        return new PortSpec(t, false, null, 0, t);
    }

    @Override
    public String toString() {
        return text;
    }
}
