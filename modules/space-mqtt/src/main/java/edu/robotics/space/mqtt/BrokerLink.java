package edu.robotics.space.mqtt;

import java.util.Map;

/**
 * The connection to the broker as the shared space uses it: connect and stay connected (reconnect
 * with back-off for as long as it is open), publish QoS 1, receive what the subscriptions match.
 * {@link HiveMqLink} is the real one; tests may drive the space through another.
 */
public interface BrokerLink extends AutoCloseable {

    /** What the link reports, on the link's own threads. */
    interface Listener {
        /** Connected (again): subscribe and re-send now. */
        void connected();

        /** The connection was lost or could not be made; the link keeps trying. */
        void disconnected(String cause);

        /** A message a subscription matched. */
        void message(Received message);
    }

    /**
     * A received message.
     *
     * @param topic          its topic
     * @param payload        its bytes
     * @param retained       delivered from the broker's retained store rather than as it was sent
     * @param contentType    the MQTT v5 content type, or {@code null}
     * @param userProperties the MQTT v5 user properties (empty over MQTT 3.1.1)
     */
    record Received(String topic, byte[] payload, boolean retained, String contentType,
                    Map<String, String> userProperties) {
    }

    /** Starts connecting; returns at once. Messages and state changes go to the listener. */
    void start(Listener listener);

    /** Whether the link is connected now. */
    boolean connected();

    /** Subscribes (QoS 1); call from {@link Listener#connected}. */
    void subscribe(String filter);

    /**
     * Publishes QoS 1 without waiting. A publish while disconnected may be lost: the space re-sends
     * its latest values after every reconnect.
     */
    void publish(String topic, byte[] payload, boolean retain, String contentType, Map<String, String> userProperties);

    /** The MQTT version in use: {@code "5"} or {@code "3.1.1"}. */
    String protocol();

    /** Disconnects cleanly (no will) and stops reconnecting; waits at most the given time. */
    void close(long waitMillis);

    @Override
    default void close() {
        close(1000);
    }
}
