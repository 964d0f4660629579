package edu.robotics.recording;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.LocalisedPose;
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
    void aLongPathIsThinnedNotCutSoTheSceneStaysBoundedAndStillStartsWhereTheRobotStarted() throws Exception {
        JsonNode last = null;
        int most = 0;
        // 20 km at 5 cm a step, a pose every second of log time: twenty times the points the scene keeps
        for (int i = 0; i <= 20 * ChannelCatalogue.TRAJECTORY_POINTS; i++) {
            for (ChannelCatalogue.Message m : catalogue.translate(post(Pose2D.ROBOT_POSE, new Pose2D(i * 50.0, 0, 0),
                    i * 1_000_000_000L))) {
                if (m.channel().topic().equals(ChannelCatalogue.TRAJECTORY_SCENE_TOPIC)) {
                    last = JSON.readTree(m.data()).get("entities").get(0).get("lines").get(0).get("points");
                    most = Math.max(most, last.size());
                }
            }
        }
        assertThat(most).isLessThanOrEqualTo(ChannelCatalogue.TRAJECTORY_POINTS);
        assertThat(last.get(0).get("x").asDouble()).as("the start is still drawn").isEqualTo(0.0);
        assertThat(last.get(last.size() - 1).get("x").asDouble()).as("up to the robot")
                .isGreaterThan(20 * ChannelCatalogue.TRAJECTORY_POINTS * 0.05 - 2);
    }

    @Test
    void withALocaliserThePathIsTheCorrectedPosesAndTheLandmarksAreInTheMap() throws Exception {
        ChannelCatalogue localised = new ChannelCatalogue(ChannelCatalogue.Settings.DEFAULT.withLocalised(true), 0);
        List<String> scenesFromOdometry = new ArrayList<>();
        for (ChannelCatalogue.Message m : localised.translate(post(Pose2D.ROBOT_POSE, new Pose2D(500, 0, 0), 1_000))) {
            scenesFromOdometry.add(m.channel().topic());
        }
        Pose2D odometry = new Pose2D(500, 0, 0);
        Pose2D correction = new Pose2D(0, 300, 0);
        List<ChannelCatalogue.Message> fromLocaliser = localised.translate(post(LocalisedPose.KEY, new LocalisedPose(
                2_000, 1, correction.compose(odometry), odometry, correction, LocalisedPose.Covariance.ZERO,
                LocalisedPose.Quality.MATCHED, 1, 100), 2_000));
        List<ChannelCatalogue.Message> landmark = localised.translate(post(MapLandmark.key("door"),
                new MapLandmark("door", 3.0, 1.0, 0.2, "visited", 5), 3_000));

        assertThat(scenesFromOdometry).as("the odometry's path drifts: not drawn").doesNotContain(
                ChannelCatalogue.TRAJECTORY_SCENE_TOPIC);
        ChannelCatalogue.Message path = fromLocaliser.stream()
                .filter(m -> m.channel().topic().equals(ChannelCatalogue.TRAJECTORY_SCENE_TOPIC)).findFirst().orElseThrow();
        JsonNode entity = JSON.readTree(path.data()).get("entities").get(0);
        assertThat(entity.get("frame_id").asText()).isEqualTo("map");
        assertThat(entity.get("lines").get(0).get("points").get(0).get("y").asDouble()).isEqualTo(0.3);
        assertThat(FoxgloveSceneUpdate.decode(landmark.get(1).data())).singleElement()
                .satisfies(c -> assertThat(c.frameId()).isEqualTo("map"));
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
