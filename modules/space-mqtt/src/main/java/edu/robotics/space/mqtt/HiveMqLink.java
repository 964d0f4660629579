package edu.robotics.space.mqtt;

import com.hivemq.client.mqtt.MqttClientSslConfig;
import com.hivemq.client.mqtt.MqttGlobalPublishFilter;
import com.hivemq.client.mqtt.datatypes.MqttQos;
import com.hivemq.client.mqtt.lifecycle.MqttClientDisconnectedContext;
import com.hivemq.client.mqtt.lifecycle.MqttDisconnectSource;
import com.hivemq.client.mqtt.mqtt3.Mqtt3AsyncClient;
import com.hivemq.client.mqtt.mqtt3.Mqtt3Client;
import com.hivemq.client.mqtt.mqtt3.Mqtt3ClientBuilder;
import com.hivemq.client.mqtt.mqtt3.lifecycle.Mqtt3ClientDisconnectedContext;
import com.hivemq.client.mqtt.mqtt3.message.connect.Mqtt3Connect;
import com.hivemq.client.mqtt.mqtt3.message.connect.Mqtt3ConnectBuilder;
import com.hivemq.client.mqtt.mqtt3.message.publish.Mqtt3Publish;
import com.hivemq.client.mqtt.mqtt5.Mqtt5AsyncClient;
import com.hivemq.client.mqtt.mqtt5.Mqtt5Client;
import com.hivemq.client.mqtt.mqtt5.Mqtt5ClientBuilder;
import com.hivemq.client.mqtt.mqtt5.datatypes.Mqtt5UserProperties;
import com.hivemq.client.mqtt.mqtt5.datatypes.Mqtt5UserPropertiesBuilder;
import com.hivemq.client.mqtt.mqtt5.lifecycle.Mqtt5ClientDisconnectedContext;
import com.hivemq.client.mqtt.mqtt5.message.connect.Mqtt5Connect;
import com.hivemq.client.mqtt.mqtt5.message.connect.Mqtt5ConnectBuilder;
import com.hivemq.client.mqtt.mqtt5.message.publish.Mqtt5Publish;
import com.hivemq.client.mqtt.mqtt5.message.publish.Mqtt5PublishBuilder;
import java.util.Collections;
import java.util.LinkedHashMap;
import java.util.Map;
import java.util.concurrent.TimeUnit;

/**
 * {@link BrokerLink} over the HiveMQ MQTT client (MQTT 5, or 3.1.1 for brokers without it: the
 * embedded Moquette). Clean start on every connection: the shared space needs no broker session,
 * since every value it shares is retained and re-sent after a reconnect. Reconnects after every
 * loss but a close, after a delay that doubles from {@code reconnectInitial} to {@code reconnectMax}
 * and starts again after a successful connection.
 */
public final class HiveMqLink implements BrokerLink {
    private final BrokerConnection settings;
    private volatile Listener listener;
    private volatile boolean closing;
    private volatile boolean connected;
    private volatile long delayMillis;
    private Mqtt5AsyncClient v5;
    private Mqtt3AsyncClient v3;
    private Mqtt5Connect connect5;
    private Mqtt3Connect connect3;

    public HiveMqLink(BrokerConnection settings) {
        this.settings = settings;
        this.delayMillis = settings.reconnectInitial().toMillis();
    }

    @Override
    public void start(Listener l) {
        this.listener = l;
        if (settings.mqtt5()) {
            startV5();
        } else {
            startV3();
        }
    }

    private MqttClientSslConfig ssl() {
        return MqttClientSslConfig.builder().trustManagerFactory(settings.trust()).build();
    }

    private void startV5() {
        Mqtt5ClientBuilder b = Mqtt5Client.builder().identifier(settings.clientId()).serverHost(settings.host())
                .serverPort(settings.port())
                .addConnectedListener(ctx -> onConnected())
                .addDisconnectedListener(this::onDisconnected);
        if (settings.trust() != null) {
            b = b.sslConfig(ssl());
        }
        Mqtt5PublishBuilder.Complete will = settings.willTopic() == null ? null
                : (Mqtt5PublishBuilder.Complete) Mqtt5Publish.builder().topic(settings.willTopic())
                        .payload(settings.willPayload()).qos(MqttQos.AT_LEAST_ONCE).retain(true)
                        .contentType(settings.willContentType()).userProperties(properties(settings.willProperties()));
        v5 = b.buildAsync();
        Mqtt5ConnectBuilder connect = Mqtt5Connect.builder().cleanStart(true)
                .keepAlive((int) settings.keepAlive().toSeconds())
                .restrictions().maximumPacketSize(settings.maxPacketBytes()).applyRestrictions();
        if (settings.willTopic() != null) {
            connect = connect.willPublish(will.build().asWill());
        }
        if (settings.username() != null) {
            connect = connect.simpleAuth().username(settings.username()).password(settings.password()).applySimpleAuth();
        }
        connect5 = connect.build();
        // a failed first attempt reaches onDisconnected too, which retries
        v5.connect(connect5);
    }

    private void startV3() {
        Mqtt3ClientBuilder b = Mqtt3Client.builder().identifier(settings.clientId()).serverHost(settings.host())
                .serverPort(settings.port())
                .addConnectedListener(ctx -> onConnected())
                .addDisconnectedListener(this::onDisconnected);
        if (settings.trust() != null) {
            b = b.sslConfig(ssl());
        }
        v3 = b.buildAsync();
        Mqtt3ConnectBuilder connect = Mqtt3Connect.builder().cleanSession(true)
                .keepAlive((int) settings.keepAlive().toSeconds());
        if (settings.willTopic() != null) {
            connect = connect.willPublish().topic(settings.willTopic()).payload(settings.willPayload())
                    .qos(MqttQos.AT_LEAST_ONCE).retain(true).applyWillPublish();
        }
        if (settings.username() != null) {
            connect = connect.simpleAuth().username(settings.username()).password(settings.password()).applySimpleAuth();
        }
        connect3 = connect.build();
        v3.connect(connect3);
    }

    private static Mqtt5UserProperties properties(Map<String, String> props) {
        Mqtt5UserPropertiesBuilder b = Mqtt5UserProperties.builder();
        props.forEach(b::add);
        return b.build();
    }

    private void onConnected() {
        // a clean start ends the client's incoming flows with the old session, global ones included:
        // register the one that receives everything again on every connection, before subscribing
        if (v5 != null) {
            v5.publishes(MqttGlobalPublishFilter.ALL, this::receive5);
        } else {
            v3.publishes(MqttGlobalPublishFilter.ALL, this::receive3);
        }
        connected = true;
        delayMillis = settings.reconnectInitial().toMillis();
        Listener l = listener;
        if (l != null) {
            l.connected();
        }
    }

    private void onDisconnected(MqttClientDisconnectedContext ctx) {
        connected = false;
        if (closing || ctx.getSource() == MqttDisconnectSource.USER) {
            return;
        }
        long delay = delayMillis;
        delayMillis = Math.min(settings.reconnectMax().toMillis(), delay * 2);
        ctx.getReconnector().reconnect(true).resubscribeIfSessionExpired(false).resubscribeIfSessionPresent(false)
                .republishIfSessionExpired(false).delay(delay, TimeUnit.MILLISECONDS);
        // the reconnector would otherwise connect without the will (seen with Mosquitto): give it the whole message
        if (ctx instanceof Mqtt5ClientDisconnectedContext c5) {
            c5.getReconnector().connect(connect5);
        } else if (ctx instanceof Mqtt3ClientDisconnectedContext c3) {
            c3.getReconnector().connect(connect3);
        }
        Listener l = listener;
        if (l != null) {
            Throwable cause = ctx.getCause();
            l.disconnected((cause == null ? "disconnected" : cause.getClass().getSimpleName() + ": " + cause.getMessage())
                    + "; next attempt in " + delay + " ms");
        }
    }

    private void receive5(Mqtt5Publish p) {
        Map<String, String> props;
        if (p.getUserProperties().asList().isEmpty()) {
            props = Collections.emptyMap();
        } else {
            props = new LinkedHashMap<>();
            for (var u : p.getUserProperties().asList()) {
                props.put(u.getName().toString(), u.getValue().toString());
            }
        }
        String contentType = p.getContentType().map(Object::toString).orElse(null);
        deliver(new Received(p.getTopic().toString(), p.getPayloadAsBytes(), p.isRetain(), contentType, props));
    }

    private void receive3(Mqtt3Publish p) {
        deliver(new Received(p.getTopic().toString(), p.getPayloadAsBytes(), p.isRetain(), null, Map.of()));
    }

    private void deliver(Received r) {
        Listener l = listener;
        if (l != null) {
            l.message(r);
        }
    }

    @Override
    public boolean connected() {
        return connected;
    }

    @Override
    public void subscribe(String filter) {
        if (v5 != null) {
            v5.subscribeWith().topicFilter(filter).qos(MqttQos.AT_LEAST_ONCE).send();
        } else {
            v3.subscribeWith().topicFilter(filter).qos(MqttQos.AT_LEAST_ONCE).send();
        }
    }

    @Override
    public void publish(String topic, byte[] payload, boolean retain, String contentType, Map<String, String> props) {
        if (v5 != null) {
            v5.publishWith().topic(topic).payload(payload).qos(MqttQos.AT_LEAST_ONCE).retain(retain)
                    .contentType(contentType).userProperties(properties(props)).send();
        } else {
            v3.publishWith().topic(topic).payload(payload).qos(MqttQos.AT_LEAST_ONCE).retain(retain).send();
        }
    }

    @Override
    public String protocol() {
        return settings.mqtt5() ? "5" : "3.1.1";
    }

    @Override
    public void close(long waitMillis) {
        closing = true;
        try {
            if (v5 != null) {
                v5.disconnect().get(waitMillis, TimeUnit.MILLISECONDS);
            } else if (v3 != null) {
                v3.disconnect().get(waitMillis, TimeUnit.MILLISECONDS);
            }
        } catch (Exception e) {
            // not connected (or the broker is gone): nothing to say goodbye to
        }
        connected = false;
    }
}
