package edu.robotics.space.mqtt;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.JsonNodeFactory;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TargetClaim;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;

/**
 * The value types that can be shared, by Java type and by wire name: landmarks, poses, object
 * vectors, target claims, and plain text, numbers and booleans. A post of any other type under a
 * shared key stays local (logged once). Immutable.
 */
public final class ValueCodecs {
    private final Map<Class<?>, ValueCodec<?>> byClass = new LinkedHashMap<>();
    private final Map<String, ValueCodec<?>> byType = new LinkedHashMap<>();

    /** The built-in codecs. */
    public static ValueCodecs standard() {
        ValueCodecs c = new ValueCodecs();
        c.add(new LandmarkCodec());
        c.add(new PoseCodec());
        c.add(new ObjectVectorsCodec());
        c.add(new ClaimCodec());
        c.add(new Plain<>("text", String.class, JsonNode::isTextual, JsonNode::textValue));
        c.add(new Plain<>("number", Double.class, n -> n.isNumber() && Double.isFinite(n.doubleValue()),
                JsonNode::doubleValue));
        c.add(new Plain<>("integer", Long.class, n -> n.isIntegralNumber() && n.canConvertToLong(), JsonNode::longValue));
        c.add(new Plain<>("boolean", Boolean.class, JsonNode::isBoolean, JsonNode::booleanValue));
        return c;
    }

    private void add(ValueCodec<?> codec) {
        byClass.put(codec.javaType(), codec);
        byType.put(codec.type(), codec);
    }

    /** The codec for values of this Java type. */
    @SuppressWarnings("unchecked")
    public <T> Optional<ValueCodec<T>> forClass(Class<T> type) {
        return Optional.ofNullable((ValueCodec<T>) byClass.get(type));
    }

    /** The codec of a wire type name. */
    public Optional<ValueCodec<?>> forType(String type) {
        return Optional.ofNullable(byType.get(type));
    }

    /** The wire type names, in documentation order. */
    public List<String> types() {
        return List.copyOf(byType.keySet());
    }

    // --- field access that says what is wrong ---

    static double number(JsonNode node, String field) throws BadPayloadException {
        JsonNode v = node.get(field);
        if (v == null || !v.isNumber() || !Double.isFinite(v.doubleValue())) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "field '" + field + "' must be a finite number");
        }
        return v.doubleValue();
    }

    static long integer(JsonNode node, String field) throws BadPayloadException {
        JsonNode v = node.get(field);
        if (v == null || !v.isIntegralNumber() || !v.canConvertToLong()) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "field '" + field + "' must be an integer");
        }
        return v.longValue();
    }

    static String text(JsonNode node, String field) throws BadPayloadException {
        JsonNode v = node.get(field);
        if (v == null || !v.isTextual()) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "field '" + field + "' must be text");
        }
        return v.textValue();
    }

    static boolean bool(JsonNode node, String field) throws BadPayloadException {
        JsonNode v = node.get(field);
        if (v == null || !v.isBoolean()) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "field '" + field + "' must be true or false");
        }
        return v.booleanValue();
    }

    static void requireObject(JsonNode node, String what) throws BadPayloadException {
        if (node == null || !node.isObject()) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, what + " must be a JSON object");
        }
    }

    /** A value whose constructor refuses it (out of range) is a bad value, not a crash. */
    private interface Construct<T> {
        T make();
    }

    static <T> T construct(Construct<T> c) throws BadPayloadException {
        try {
            return c.make();
        } catch (IllegalArgumentException | NullPointerException e) {
            throw new BadPayloadException(BadPayloadReason.BAD_VALUE, e.getMessage());
        }
    }

    /** {@code landmark}: a {@link MapLandmark}, position in the shared frame, visit time as a Unix time. */
    static final class LandmarkCodec implements ValueCodec<MapLandmark> {
        public String type() {
            return "landmark";
        }

        public Class<MapLandmark> javaType() {
            return MapLandmark.class;
        }

        public JsonNode encode(MapLandmark m, ValueContext c, JsonNodeFactory json) {
            double[] xy = c.frame().toShared(m.xM(), m.yM());
            return json.objectNode().put("id", m.id()).put("x_m", xy[0]).put("y_m", xy[1]).put("radius_m", m.radiusM())
                    .put("label", m.label()).put("visited_unix_ns", c.toUnix(m.visitedNanos()));
        }

        public MapLandmark decode(JsonNode n, ValueContext c) throws BadPayloadException {
            requireObject(n, "a landmark");
            String id = text(n, "id");
            double[] xy = c.frame().toLocal(number(n, "x_m"), number(n, "y_m"));
            double r = number(n, "radius_m");
            if (r < 0) {
                throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "radius_m must be >= 0");
            }
            String label = text(n, "label");
            long visited = c.toClock(integer(n, "visited_unix_ns"));
            return construct(() -> new MapLandmark(id, xy[0], xy[1], r, label, visited));
        }
    }

    /** {@code pose}: a {@link Pose2D} in the shared frame, millimetres and radians. */
    static final class PoseCodec implements ValueCodec<Pose2D> {
        public String type() {
            return "pose";
        }

        public Class<Pose2D> javaType() {
            return Pose2D.class;
        }

        public JsonNode encode(Pose2D p, ValueContext c, JsonNodeFactory json) {
            return pose(c.frame().toShared(p), json);
        }

        static ObjectNode pose(Pose2D p, JsonNodeFactory json) {
            return json.objectNode().put("x_mm", p.xMm()).put("y_mm", p.yMm()).put("heading_rad", p.headingRad());
        }

        public Pose2D decode(JsonNode n, ValueContext c) throws BadPayloadException {
            return c.frame().toLocal(read(n));
        }

        static Pose2D read(JsonNode n) throws BadPayloadException {
            requireObject(n, "a pose");
            double x = number(n, "x_mm");
            double y = number(n, "y_mm");
            double h = number(n, "heading_rad");
            return construct(() -> new Pose2D(x, y, h));
        }
    }

    /**
     * {@code object-vectors}: a {@link MapVectors}; world-frame vectors and the robot pose are placed in
     * the shared frame, laser-frame vectors travel unchanged.
     */
    static final class ObjectVectorsCodec implements ValueCodec<MapVectors> {
        /** More objects than any scan yields: a larger list is someone else's data, not ours. */
        private static final int MAX_VECTORS = 1000;

        public String type() {
            return "object-vectors";
        }

        public Class<MapVectors> javaType() {
            return MapVectors.class;
        }

        public JsonNode encode(MapVectors v, ValueContext c, JsonNodeFactory json) {
            ObjectNode out = json.objectNode().put("scan", v.scanCounter())
                    .put("acquired_unix_ns", c.toUnix(v.acquisitionNanos()));
            out.set("robot_pose", v.robotPose() == null ? json.nullNode()
                    : PoseCodec.pose(c.frame().toShared(v.robotPose()), json));
            ArrayNode list = out.putArray("vectors");
            for (MapVector m : v.vectors()) {
                double[] xy = m.isWorld() ? c.frame().toShared(m.xM(), m.yM()) : new double[] {m.xM(), m.yM()};
                list.addObject().put("frame", m.frameId()).put("x_m", xy[0]).put("y_m", xy[1])
                        .put("radius_m", m.radiusM()).put("sensor_x_m", m.sensorXM()).put("sensor_y_m", m.sensorYM())
                        .put("residual_m", m.residualM()).put("points", m.points()).put("first_index", m.firstIndex())
                        .put("last_index", m.lastIndex()).put("partly_hidden", m.partlyHidden())
                        .put("visible_fraction", m.visibleFraction());
            }
            return out;
        }

        public MapVectors decode(JsonNode n, ValueContext c) throws BadPayloadException {
            requireObject(n, "object vectors");
            long scan = integer(n, "scan");
            long acquired = c.toClock(integer(n, "acquired_unix_ns"));
            JsonNode poseNode = n.get("robot_pose");
            Pose2D pose = poseNode == null || poseNode.isNull() ? null : c.frame().toLocal(PoseCodec.read(poseNode));
            JsonNode list = n.get("vectors");
            if (list == null || !list.isArray() || list.size() > MAX_VECTORS) {
                throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "field 'vectors' must be a list of at most "
                        + MAX_VECTORS + " objects");
            }
            List<MapVector> vectors = new ArrayList<>(list.size());
            for (JsonNode m : list) {
                requireObject(m, "a vector");
                String frame = text(m, "frame");
                double x = number(m, "x_m");
                double y = number(m, "y_m");
                double[] xy = "world".equals(frame) ? c.frame().toLocal(x, y) : new double[] {x, y};
                vectors.add(new MapVector(frame, xy[0], xy[1], number(m, "radius_m"), number(m, "sensor_x_m"),
                        number(m, "sensor_y_m"), number(m, "residual_m"), (int) integer(m, "points"),
                        (int) integer(m, "first_index"), (int) integer(m, "last_index"), scan, acquired,
                        bool(m, "partly_hidden"), number(m, "visible_fraction")));
            }
            return construct(() -> new MapVectors(vectors, scan, acquired, pose));
        }
    }

    /** {@code target-claim}: a {@link TargetClaim}, position in the shared frame. */
    static final class ClaimCodec implements ValueCodec<TargetClaim> {
        public String type() {
            return "target-claim";
        }

        public Class<TargetClaim> javaType() {
            return TargetClaim.class;
        }

        public JsonNode encode(TargetClaim t, ValueContext c, JsonNodeFactory json) {
            double[] xy = c.frame().toShared(t.xM(), t.yM());
            return json.objectNode().put("x_m", xy[0]).put("y_m", xy[1]).put("radius_m", t.radiusM())
                    .put("distance_m", t.distanceM()).put("active", t.active()).put("ticket", t.ticket());
        }

        public TargetClaim decode(JsonNode n, ValueContext c) throws BadPayloadException {
            requireObject(n, "a target claim");
            double[] xy = c.frame().toLocal(number(n, "x_m"), number(n, "y_m"));
            double r = number(n, "radius_m");
            double d = number(n, "distance_m");
            boolean active = bool(n, "active");
            long ticket = integer(n, "ticket");
            return construct(() -> new TargetClaim(xy[0], xy[1], r, d, active, ticket));
        }
    }

    /** Text, numbers and booleans: the JSON value itself; no frame. */
    static final class Plain<T> implements ValueCodec<T> {
        private final String type;
        private final Class<T> javaType;
        private final java.util.function.Predicate<JsonNode> accepts;
        private final java.util.function.Function<JsonNode, T> read;

        Plain(String type, Class<T> javaType, java.util.function.Predicate<JsonNode> accepts,
              java.util.function.Function<JsonNode, T> read) {
            this.type = type;
            this.javaType = javaType;
            this.accepts = accepts;
            this.read = read;
        }

        public String type() {
            return type;
        }

        public Class<T> javaType() {
            return javaType;
        }

        public JsonNode encode(T value, ValueContext c, JsonNodeFactory json) {
            return plain(value, json);
        }

        private static JsonNode plain(Object v, JsonNodeFactory json) {
            if (v instanceof String s) {
                return json.textNode(s);
            }
            if (v instanceof Double d) {
                if (!Double.isFinite(d)) {
                    throw new IllegalArgumentException(d + " has no JSON form");
                }
                return json.numberNode(d);
            }
            if (v instanceof Long l) {
                return json.numberNode(l);
            }
            return json.booleanNode((Boolean) v);
        }

        public T decode(JsonNode n, ValueContext c) throws BadPayloadException {
            if (n == null || !accepts.test(n)) {
                throw new BadPayloadException(BadPayloadReason.BAD_VALUE, "the value must be " + type);
            }
            return read.apply(n);
        }
    }
}
