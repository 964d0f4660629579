package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.MqttSpace;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.testkit.TestSystem;
import java.net.InetSocketAddress;
import java.net.ServerSocket;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import org.junit.jupiter.api.Test;

/** The shared space as a local space, with no broker reachable (nothing listens on its port). */
class MqttSpaceLocalTest {
    private static String deadBroker() throws Exception {
        try (ServerSocket s = new ServerSocket()) {
            s.bind(new InetSocketAddress("127.0.0.1", 0));
            return "mqtt://127.0.0.1:" + s.getLocalPort();
        }
    }

    @Test
    void aListenerSubscribedBeforeTheSpaceIsConfiguredGetsThePosts() throws Exception {
        // the flight recorder subscribes before the modules start
        MqttSpace space = new MqttSpace();
        List<Post<?>> seen = new CopyOnWriteArrayList<>();
        space.subscribe("", seen::add);
        try (TestSystem sys = TestSystem.builder().module(space).parameter("space.robot", "alpha")
                .parameter("space.broker", deadBroker()).build()) {
            sys.post(MapLandmark.key("object-1"), new MapLandmark("object-1", 1, 2, 0.15, "cylinder", 0));
            assertThat(seen).extracting(p -> p.key().name()).contains("landmarks/object-1");
        }
    }
}
