package edu.robotics.space.mqtt;

import java.time.Duration;
import java.util.Map;
import javax.net.ssl.TrustManagerFactory;

/**
 * How to reach the broker: address, TLS trust, credentials, protocol version, keep-alive, the
 * reconnect back-off, and the will the broker publishes for this robot if it vanishes. Immutable.
 *
 * @param host              broker host
 * @param port              broker port
 * @param trust             trusted CAs for {@code mqtts://}, or {@code null} for plain TCP
 * @param username          user name, or {@code null}
 * @param password          password, or {@code null}
 * @param clientId          MQTT client identifier
 * @param mqtt5             MQTT 5 (else 3.1.1)
 * @param keepAlive         keep-alive interval (a silent broker is noticed within 1.5 times this)
 * @param maxPacketBytes    largest packet this client accepts (MQTT 5: the broker drops larger ones for it)
 * @param reconnectInitial  first reconnect delay
 * @param reconnectMax      the reconnect delay doubles up to this
 * @param willTopic         the will's topic, or {@code null} for no will (an observer)
 * @param willPayload       the will's payload
 * @param willProperties    the will's user properties (MQTT 5)
 * @param willContentType   the will's content type (MQTT 5)
 */
public record BrokerConnection(String host, int port, TrustManagerFactory trust, String username, byte[] password,
                               String clientId, boolean mqtt5, Duration keepAlive, int maxPacketBytes,
                               Duration reconnectInitial, Duration reconnectMax, String willTopic, byte[] willPayload,
                               Map<String, String> willProperties, String willContentType) {
}
