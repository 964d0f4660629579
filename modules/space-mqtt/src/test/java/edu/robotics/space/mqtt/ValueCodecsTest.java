package edu.robotics.space.mqtt;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TargetClaim;
import java.util.List;
import org.junit.jupiter.api.Test;

class ValueCodecsTest {
    private static final ValueCodecs CODECS = ValueCodecs.standard();
    private static final JsonNodeFactory JSON = JsonNodeFactory.instance;
    /** robot A starts at (1, 1) facing +y; robot B at the shared origin; their clocks differ by an hour */
    private static final ValueContext A = new ValueContext(new SharedFrame(1, 1, Math.PI / 2), 1_000_000_000_000L);
    private static final ValueContext B = new ValueContext(SharedFrame.IDENTITY, 1_000_000_000_000L + 3_600_000_000_000L);

    @SuppressWarnings("unchecked")
    private static <T> T through(T value, ValueContext from, ValueContext to) throws BadPayloadException {
        ValueCodec<T> codec = (ValueCodec<T>) CODECS.forClass(value.getClass()).orElseThrow();
        JsonNode wire = codec.encode(value, from, JSON);
        return codec.decode(wire, to);
    }

    @Test
    void landmarkArrivesInTheReceiversFrame() throws Exception {
        MapLandmark sent = new MapLandmark("object-3", 1.0, 0.0, 0.15, "cylinder", 5_000_000_000L);
        MapLandmark got = through(sent, A, B);
        // A's (1, 0) is one metre ahead of A's start, which faces +y from (1, 1): (1, 2) shared
        assertThat(got.xM()).isCloseTo(1.0, within(1e-12));
        assertThat(got.yM()).isCloseTo(2.0, within(1e-12));
        assertThat(got.radiusM()).isEqualTo(0.15);
        assertThat(got.id()).isEqualTo("object-3");
        // the same instant on B's clock, whose epoch offset is an hour later
        assertThat(got.visitedNanos()).isEqualTo(5_000_000_000L - 3_600_000_000_000L);
    }

    @Test
    void landmarkGoesBackUnchangedThroughTheInverseFrame() throws Exception {
        MapLandmark sent = new MapLandmark("object-3", -2.5, 0.7, 0.1, "cylinder", 42);
        MapLandmark got = through(sent, A, A);
        assertThat(got.xM()).isCloseTo(-2.5, within(1e-12));
        assertThat(got.yM()).isCloseTo(0.7, within(1e-12));
        assertThat(got.visitedNanos()).isEqualTo(42);
    }

    @Test
    void poseTurnsWithTheFrame() throws Exception {
        Pose2D got = through(new Pose2D(1000, 0, 0), A, B);
        assertThat(got.xMm()).isCloseTo(1000, within(1e-9));
        assertThat(got.yMm()).isCloseTo(2000, within(1e-9));
        assertThat(got.headingRad()).isCloseTo(Math.PI / 2, within(1e-12));
    }

    @Test
    void worldVectorsMoveAndLaserFrameVectorsDoNot() throws Exception {
        MapVector world = new MapVector("world", 1, 0, 0.1, 2, 0, 0.001, 12, 10, 21, 7, 99, true, 0.6);
        MapVector laser = new MapVector("laser", 3, 0.5, 0.1, 3, 0.5, 0.001, 12, 40, 51, 7, 99);
        MapVectors got = through(new MapVectors(List.of(world, laser), 7, 99, new Pose2D(0, 0, 0)), A, B);
        assertThat(got.vectors().get(0).xM()).isCloseTo(1, within(1e-12));
        assertThat(got.vectors().get(0).yM()).isCloseTo(2, within(1e-12));
        assertThat(got.vectors().get(0).partlyHidden()).isTrue();
        assertThat(got.vectors().get(0).visibleFraction()).isEqualTo(0.6);
        assertThat(got.vectors().get(1).xM()).isEqualTo(3);
        assertThat(got.vectors().get(1).yM()).isEqualTo(0.5);
        assertThat(got.robotPose().xMm()).isCloseTo(1000, within(1e-9));
        assertThat(got.scanCounter()).isEqualTo(7);
    }

    @Test
    void claimKeepsItsDistanceAndMovesWithTheFrame() throws Exception {
        TargetClaim got = through(new TargetClaim(1, 0, 0.15, 2.5, true, 0), A, B);
        assertThat(got.xM()).isCloseTo(1, within(1e-12));
        assertThat(got.yM()).isCloseTo(2, within(1e-12));
        assertThat(got.distanceM()).isEqualTo(2.5);
        assertThat(got.active()).isTrue();
    }

    @Test
    void plainValuesAreTheJsonValuesThemselves() throws Exception {
        assertThat(through("hello", A, B)).isEqualTo("hello");
        assertThat(through(2.5, A, B)).isEqualTo(2.5);
        assertThat(through(7L, A, B)).isEqualTo(7L);
        assertThat(through(true, A, B)).isTrue();
        assertThat(CODECS.forClass(String.class).orElseThrow().encode("x", A, JSON).isTextual()).isTrue();
    }

    @Test
    void aValueThatDoesNotFitItsTypeIsABadValue() {
        ValueCodec<?> landmark = CODECS.forType("landmark").orElseThrow();
        assertThatThrownBy(() -> landmark.decode(JSON.objectNode().put("id", "x"), B))
                .isInstanceOf(BadPayloadException.class).hasMessageContaining("x_m");
        assertThatThrownBy(() -> landmark.decode(JSON.textNode("landmark"), B)).isInstanceOf(BadPayloadException.class);
        ValueCodec<?> pose = CODECS.forType("pose").orElseThrow();
        assertThatThrownBy(() -> pose.decode(JSON.objectNode().put("x_mm", 1).put("y_mm", 1).put("heading_rad", "north"),
                B)).isInstanceOf(BadPayloadException.class);
        ValueCodec<?> claim = CODECS.forType("target-claim").orElseThrow();
        assertThatThrownBy(() -> claim.decode(JSON.objectNode().put("x_m", 1).put("y_m", 1).put("radius_m", 0.1)
                .put("distance_m", -1).put("active", true), B)).isInstanceOf(BadPayloadException.class)
                .satisfies(e -> assertThat(((BadPayloadException) e).reason()).isEqualTo(BadPayloadReason.BAD_VALUE));
    }

    @Test
    void contentTypeNamesTheValueType() {
        assertThat(CODECS.forType("landmark").orElseThrow().contentType())
                .isEqualTo("application/vnd.robot-space.landmark.v1+json");
    }
}
