package edu.robotics.space.mqtt;

import java.net.URI;
import java.net.URISyntaxException;

/**
 * Where the broker is ({@code space.broker}): {@code embedded} (a broker inside this process),
 * {@code mqtt://HOST[:PORT]} (TCP, port 1883 by default) or {@code mqtts://HOST[:PORT]} (TLS, 8883).
 * Immutable.
 *
 * @param embedded whether the broker runs in this process
 * @param tls      whether the connection is TLS
 * @param host     host name or address (for embedded: filled in from {@code space.embedded_listen})
 * @param port     port
 */
public record BrokerAddress(boolean embedded, boolean tls, String host, int port) {

    /** Parses the value; {@link IllegalArgumentException} says what is expected. */
    public static BrokerAddress parse(String text) {
        String t = text.strip();
        if (t.equals("embedded")) {
            return new BrokerAddress(true, false, null, 0);
        }
        URI uri;
        try {
            uri = new URI(t);
        } catch (URISyntaxException e) {
            throw new IllegalArgumentException("'" + t + "' is not a broker address: " + expected());
        }
        String scheme = uri.getScheme();
        if (scheme == null || !(scheme.equals("mqtt") || scheme.equals("mqtts"))) {
            throw new IllegalArgumentException("'" + t + "': unknown scheme " + (scheme == null ? "(none)" : "'" + scheme
                    + "'") + "; " + expected());
        }
        String host = uri.getHost();
        if (host == null || host.isEmpty()) {
            throw new IllegalArgumentException("'" + t + "' names no host; " + expected());
        }
        if (uri.getPath() != null && !uri.getPath().isEmpty() || uri.getQuery() != null || uri.getUserInfo() != null) {
            throw new IllegalArgumentException("'" + t + "': only scheme, host and port are allowed (credentials go in"
                    + " space.credentials_file); " + expected());
        }
        boolean tls = scheme.equals("mqtts");
        int port = uri.getPort() < 0 ? (tls ? 8883 : 1883) : uri.getPort();
        if (port < 1 || port > 65535) {
            throw new IllegalArgumentException("'" + t + "': port " + port + " is not 1-65535");
        }
        if (host.startsWith("[") && host.endsWith("]")) {
            host = host.substring(1, host.length() - 1);
        }
        return new BrokerAddress(false, tls, host, port);
    }

    /** {@code HOST:PORT} for the embedded broker's listener ({@code space.embedded_listen}). */
    public static BrokerAddress embeddedListener(String text) {
        String t = text.strip();
        int colon = t.lastIndexOf(':');
        if (colon <= 0 || colon == t.length() - 1) {
            throw new IllegalArgumentException("'" + t + "' is not HOST:PORT (e.g. 127.0.0.1:1883; port 0 picks a free one)");
        }
        int port;
        try {
            port = Integer.parseInt(t.substring(colon + 1));
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException("'" + t + "': the port is not a number");
        }
        if (port < 0 || port > 65535) {
            throw new IllegalArgumentException("'" + t + "': port " + port + " is not 0-65535");
        }
        return new BrokerAddress(true, false, t.substring(0, colon), port);
    }

    private static String expected() {
        return "expected embedded, mqtt://HOST[:PORT] or mqtts://HOST[:PORT]";
    }

    @Override
    public String toString() {
        if (embedded) {
            return "embedded broker on " + host + ":" + port;
        }
        String h = host.contains(":") ? "[" + host + "]" : host;
        return (tls ? "mqtts://" : "mqtt://") + h + ":" + port;
    }
}
