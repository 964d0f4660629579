package edu.robotics.recording;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.mcap.schema.FoxgloveSceneUpdate;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The catalogue's viewer scenes: landmarks and the driven path for the 3D panel (foxglove format). */
class ChannelCatalogueTest {
    private static final ObjectMapper JSON = new ObjectMapper();
    private final ChannelCatalogue catalogue = new ChannelCatalogue(ChannelCatalogue.Settings.DEFAULT, 0);
    private long sequence;

    private <T> Post<T> post(Key<T> key, T value, long timeNanos) {
        return new Post<>(key, value, timeNanos, ++sequence, 0, "test");
    }

    @Test
    void aLandmarkIsItsJsonRecordAndACylinderEntityAddedToTheLandmarkScene() throws Exception {
        List<ChannelCatalogue.Message> m = catalogue.translate(post(MapLandmark.key("door"),
                new MapLandmark("door", 3.0, 1.0, 0.2, "visited", 5), 1_000));
        assertThat(m).extracting(x -> x.channel().topic()).containsExactly("landmarks/door", "scene/landmarks");
        ChannelCatalogue.Message scene = m.get(1);
        assertThat(scene.channel().schemaName()).isEqualTo("foxglove.SceneUpdate");
        JsonNode update = JSON.readTree(scene.data());
        assertThat(update.get("deletions")).as("adds, keeps the landmarks posted before").isEmpty();
        List<FoxgloveSceneUpdate.Cylinder> c = FoxgloveSceneUpdate.decode(scene.data());
        assertThat(c).singleElement().satisfies(cyl -> {
            assertThat(cyl.id()).isEqualTo("landmark/door");
            assertThat(cyl.frameId()).isEqualTo("world");
            assertThat(cyl.xM()).isEqualTo(3.0);
            assertThat(cyl.diameterM()).isEqualTo(0.4);
        });
    }

    @Test
    void theRobotPathIsALineStripInTheWorldWrittenAtMostOnceASecond() throws Exception {
        List<ChannelCatalogue.Message> trajectory = new ArrayList<>();
        for (int i = 0; i <= 25; i++) { // 10 cm every 100 ms for 2.5 s
            for (ChannelCatalogue.Message m : catalogue.translate(post(Pose2D.ROBOT_POSE, new Pose2D(i * 100.0, 0, 0),
                    i * 100_000_000L))) {
                if (m.channel().topic().equals(ChannelCatalogue.TRAJECTORY_SCENE_TOPIC)) {
                    trajectory.add(m);
                }
            }
        }
        assertThat(trajectory).extracting(ChannelCatalogue.Message::logTimeNanos)
                .containsExactly(0L, 1_000_000_000L, 2_000_000_000L);
        JsonNode entity = JSON.readTree(trajectory.get(2).data()).get("entities").get(0);
        assertThat(entity.get("frame_id").asText()).isEqualTo("world");
        JsonNode points = entity.get("lines").get(0).get("points");
        assertThat(points).hasSize(21);
        assertThat(points.get(20).get("x").asDouble()).isEqualTo(2.0);
    }

    @Test
    void aRobotStandingStillAddsNoTrajectory() {
        int scenes = 0;
        for (int i = 0; i < 30; i++) {
            for (ChannelCatalogue.Message m : catalogue.translate(post(Pose2D.ROBOT_POSE, new Pose2D(1, 2, 0),
                    i * 100_000_000L))) {
                scenes += m.channel().topic().equals(ChannelCatalogue.TRAJECTORY_SCENE_TOPIC) ? 1 : 0;
            }
        }
        assertThat(scenes).isEqualTo(1);
    }

    @Test
    void theRos2FormatHasNoSceneTopics() {
        ChannelCatalogue ros2 = new ChannelCatalogue(ChannelCatalogue.Settings.DEFAULT
                .withFormat(ChannelCatalogue.Format.ROS2), 0);
        List<String> topics = new ArrayList<>();
        for (ChannelCatalogue.Message m : ros2.translate(post(Pose2D.ROBOT_POSE, new Pose2D(0, 0, 0), 0))) {
            topics.add(m.channel().topic());
        }
        for (ChannelCatalogue.Message m : ros2.translate(post(MapLandmark.key("a"), new MapLandmark("a", 1, 1, 0.1,
                "x", 0), 0))) {
            topics.add(m.channel().topic());
        }
        assertThat(topics).containsExactly("/robot/pose", "/tf", "/landmarks/a");
    }
}
