package edu.robotics.mcap.schema;

import static edu.robotics.mcap.schema.JsonMessages.*;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;

/**
 * Upright cylinders (detected objects, landmarks) as a {@code foxglove.SceneUpdate} JSON message
 * (schema {@value #SCHEMA_NAME}).
 *
 * <p>Each message first deletes every entity of the topic (deletion type ALL at the message time),
 * then adds one entity per cylinder, in the cylinder's frame, lifetime 0 (until replaced), standing on
 * the floor, with the cylinder's metadata as the entity's key/value metadata (which a writer can use
 * to carry exact values; {@link #decode} returns it).
 */
public final class FoxgloveSceneUpdate {

    public static final String SCHEMA_NAME = "foxglove.SceneUpdate";
    public static final String SCHEMA_ENCODING = "jsonschema";
    public static final String MESSAGE_ENCODING = "json";

    private static final String WHAT = SCHEMA_NAME;
    /** SceneEntityDeletion type ALL: remove every entity on the topic. */
    private static final int DELETE_ALL = 1;

    /**
     * How the cylinders look.
     *
     * @param heightM cylinder height, m (the laser sees only a slice; this is for display)
     * @param r       red 0..1
     * @param g       green 0..1
     * @param b       blue 0..1
     * @param a       opacity 0..1
     */
    public record Style(double heightM, double r, double g, double b, double a) {
        /** 0.5 m high, orange, slightly transparent. */
        public static final Style DEFAULT = new Style(0.5, 1.0, 0.55, 0.0, 0.8);
    }

    private static final String VEC3 = "{\"type\": \"object\", \"properties\": {\"x\": {\"type\": \"number\"}, "
            + "\"y\": {\"type\": \"number\"}, \"z\": {\"type\": \"number\"}}}";
    private static final String TIME = "{\"type\": \"object\", \"properties\": {\"sec\": {\"type\": \"integer\", "
            + "\"minimum\": 0}, \"nsec\": {\"type\": \"integer\", \"minimum\": 0, \"maximum\": 999999999}}}";
    private static final String POSE = "{\"type\": \"object\", \"properties\": {\"position\": " + VEC3
            + ", \"orientation\": {\"type\": \"object\", \"properties\": {\"x\": {\"type\": \"number\"}, "
            + "\"y\": {\"type\": \"number\"}, \"z\": {\"type\": \"number\"}, \"w\": {\"type\": \"number\"}}}}}";
    private static final String COLOR = "{\"type\": \"object\", \"properties\": {\"r\": {\"type\": \"number\"}, "
            + "\"g\": {\"type\": \"number\"}, \"b\": {\"type\": \"number\"}, \"a\": {\"type\": \"number\"}}}";
    private static final String ANY_LIST = "{\"type\": \"array\", \"items\": {\"type\": \"object\"}}";

    private static final String SCHEMA = "{\n"
            + "  \"title\": \"foxglove.SceneUpdate\",\n"
            + "  \"description\": \"Entities to delete and to add or replace in a 3D scene (subset used here: cylinders)\",\n"
            + "  \"type\": \"object\",\n"
            + "  \"properties\": {\n"
            + "    \"deletions\": {\"type\": \"array\", \"items\": {\"type\": \"object\", \"properties\": {\n"
            + "      \"timestamp\": " + TIME + ",\n"
            + "      \"type\": {\"type\": \"integer\", \"description\": \"0 = the entity with this id, 1 = all entities of the topic\"},\n"
            + "      \"id\": {\"type\": \"string\"}}}},\n"
            + "    \"entities\": {\"type\": \"array\", \"items\": {\"type\": \"object\", \"properties\": {\n"
            + "      \"timestamp\": " + TIME + ",\n"
            + "      \"frame_id\": {\"type\": \"string\"},\n"
            + "      \"id\": {\"type\": \"string\", \"description\": \"Replaces an earlier entity with the same id\"},\n"
            + "      \"lifetime\": {\"type\": \"object\", \"description\": \"0 = until replaced or deleted\", "
            + "\"properties\": {\"sec\": {\"type\": \"integer\"}, \"nsec\": {\"type\": \"integer\"}}},\n"
            + "      \"frame_locked\": {\"type\": \"boolean\"},\n"
            + "      \"metadata\": {\"type\": \"array\", \"items\": {\"type\": \"object\", \"properties\": "
            + "{\"key\": {\"type\": \"string\"}, \"value\": {\"type\": \"string\"}}}},\n"
            + "      \"arrows\": " + ANY_LIST + ", \"cubes\": " + ANY_LIST + ", \"spheres\": " + ANY_LIST + ",\n"
            + "      \"cylinders\": {\"type\": \"array\", \"items\": {\"type\": \"object\", \"properties\": {\n"
            + "        \"pose\": " + POSE + ",\n"
            + "        \"size\": " + VEC3 + ",\n"
            + "        \"bottom_scale\": {\"type\": \"number\"}, \"top_scale\": {\"type\": \"number\"},\n"
            + "        \"color\": " + COLOR + "}}},\n"
            + "      \"lines\": " + ANY_LIST + ", \"triangles\": " + ANY_LIST + ", \"texts\": " + ANY_LIST
            + ", \"models\": " + ANY_LIST + "}}}\n"
            + "  }\n"
            + "}\n";

    private FoxgloveSceneUpdate() {
    }

    /** The JSON Schema text for the Schema record. */
    public static byte[] schemaData() {
        return utf8(SCHEMA);
    }

    /**
     * One upright cylinder.
     *
     * @param id        entity id (unique within the message)
     * @param frameId   frame of the position
     * @param xM        centre, m
     * @param yM        centre, m
     * @param diameterM diameter, m
     * @param metadata  the entity's key/value metadata, in order
     */
    public record Cylinder(String id, String frameId, double xM, double yM, double diameterM,
                           Map<String, String> metadata) {
        public Cylinder {
            Objects.requireNonNull(id, "id");
            Objects.requireNonNull(frameId, "frameId");
            metadata = java.util.Collections.unmodifiableMap(new LinkedHashMap<>(metadata));
        }
    }

    /** Encodes cylinders that replace everything the topic showed before (nanoseconds &ge; 0). */
    public static byte[] encode(List<Cylinder> cylinders, long timestampNanos, Style style) {
        return encode(cylinders, timestampNanos, style, true);
    }

    /**
     * Encodes cylinders that add to (or, by id, replace) what the topic showed before: viewers keep
     * entities by id, so a topic of landmarks posted one at a time shows all of them.
     */
    public static byte[] encodeAdded(List<Cylinder> cylinders, long timestampNanos, Style style) {
        return encode(cylinders, timestampNanos, style, false);
    }

    /**
     * Encodes one entity holding a line strip through the points (x, y at z = 0), e.g. the path the robot
     * drove; it replaces the entity of the same id.
     *
     * @param thicknessM line width, m
     */
    public static byte[] encodeLineStrip(String id, String frameId, double[] xsM, double[] ysM, int count,
                                         long timestampNanos, double thicknessM, Style color) {
        return write(g -> {
            g.writeStartObject();
            g.writeArrayFieldStart("deletions");
            g.writeEndArray();
            g.writeArrayFieldStart("entities");
            g.writeStartObject();
            writeTime(g, "timestamp", timestampNanos);
            g.writeStringField("frame_id", frameId);
            g.writeStringField("id", id);
            g.writeObjectFieldStart("lifetime");
            g.writeNumberField("sec", 0);
            g.writeNumberField("nsec", 0);
            g.writeEndObject();
            g.writeBooleanField("frame_locked", false);
            for (String empty : List.of("metadata", "arrows", "cubes", "spheres", "cylinders")) {
                g.writeArrayFieldStart(empty);
                g.writeEndArray();
            }
            g.writeArrayFieldStart("lines");
            g.writeStartObject();
            g.writeNumberField("type", 0); // LINE_STRIP
            FoxgloveLaserScan.writeIdentityPose(g, "pose");
            g.writeNumberField("thickness", thicknessM);
            g.writeBooleanField("scale_invariant", false);
            g.writeArrayFieldStart("points");
            for (int i = 0; i < count; i++) {
                g.writeStartObject();
                g.writeNumberField("x", xsM[i]);
                g.writeNumberField("y", ysM[i]);
                g.writeNumberField("z", 0);
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeObjectFieldStart("color");
            g.writeNumberField("r", color.r());
            g.writeNumberField("g", color.g());
            g.writeNumberField("b", color.b());
            g.writeNumberField("a", color.a());
            g.writeEndObject();
            g.writeArrayFieldStart("colors");
            g.writeEndArray();
            g.writeArrayFieldStart("indices");
            g.writeEndArray();
            g.writeEndObject();
            g.writeEndArray();
            for (String empty : List.of("triangles", "texts", "models")) {
                g.writeArrayFieldStart(empty);
                g.writeEndArray();
            }
            g.writeEndObject();
            g.writeEndArray();
            g.writeEndObject();
        });
    }

    private static byte[] encode(List<Cylinder> cylinders, long timestampNanos, Style style, boolean replaceAll) {
        return write(g -> {
            g.writeStartObject();
            g.writeArrayFieldStart("deletions");
            if (replaceAll) {
                g.writeStartObject();
                writeTime(g, "timestamp", timestampNanos);
                g.writeNumberField("type", DELETE_ALL);
                g.writeStringField("id", "");
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeArrayFieldStart("entities");
            for (Cylinder v : cylinders) {
                g.writeStartObject();
                writeTime(g, "timestamp", timestampNanos);
                g.writeStringField("frame_id", v.frameId());
                g.writeStringField("id", v.id());
                g.writeObjectFieldStart("lifetime");
                g.writeNumberField("sec", 0);
                g.writeNumberField("nsec", 0);
                g.writeEndObject();
                g.writeBooleanField("frame_locked", false);
                g.writeArrayFieldStart("metadata");
                for (Map.Entry<String, String> e : v.metadata().entrySet()) {
                    g.writeStartObject();
                    g.writeStringField("key", e.getKey());
                    g.writeStringField("value", e.getValue());
                    g.writeEndObject();
                }
                g.writeEndArray();
                for (String empty : List.of("arrows", "cubes", "spheres")) {
                    g.writeArrayFieldStart(empty);
                    g.writeEndArray();
                }
                g.writeArrayFieldStart("cylinders");
                g.writeStartObject();
                g.writeObjectFieldStart("pose");
                g.writeObjectFieldStart("position");
                g.writeNumberField("x", v.xM());
                g.writeNumberField("y", v.yM());
                g.writeNumberField("z", style.heightM() / 2); // stands on the floor
                g.writeEndObject();
                g.writeObjectFieldStart("orientation");
                g.writeNumberField("x", 0);
                g.writeNumberField("y", 0);
                g.writeNumberField("z", 0);
                g.writeNumberField("w", 1);
                g.writeEndObject();
                g.writeEndObject();
                g.writeObjectFieldStart("size");
                g.writeNumberField("x", v.diameterM());
                g.writeNumberField("y", v.diameterM());
                g.writeNumberField("z", style.heightM());
                g.writeEndObject();
                g.writeNumberField("bottom_scale", 1);
                g.writeNumberField("top_scale", 1);
                g.writeObjectFieldStart("color");
                g.writeNumberField("r", style.r());
                g.writeNumberField("g", style.g());
                g.writeNumberField("b", style.b());
                g.writeNumberField("a", style.a());
                g.writeEndObject();
                g.writeEndObject();
                g.writeEndArray();
                for (String empty : List.of("lines", "triangles", "texts", "models")) {
                    g.writeArrayFieldStart(empty);
                    g.writeEndArray();
                }
                g.writeEndObject();
            }
            g.writeEndArray();
            g.writeEndObject();
        });
    }

    /**
     * The first cylinder of each entity of a {@code foxglove.SceneUpdate} JSON message, with the
     * entity's id, frame and metadata.
     *
     * @throws MessageDecodeException if the message is malformed or an entity has no cylinder
     */
    public static List<Cylinder> decode(byte[] json) {
        JsonNode root = parse(json, WHAT);
        List<Cylinder> out = new ArrayList<>();
        for (JsonNode entity : array(root, "entities", WHAT)) {
            Map<String, String> md = new LinkedHashMap<>();
            for (JsonNode kv : entity.path("metadata")) {
                md.put(kv.path("key").asText(), kv.path("value").asText());
            }
            JsonNode cylinders = array(entity, "cylinders", WHAT);
            if (cylinders.isEmpty()) {
                throw new MessageDecodeException(WHAT + ": entity " + entity.path("id").asText() + " has no cylinder");
            }
            JsonNode c = cylinders.get(0);
            JsonNode position = object(object(c, "pose", WHAT), "position", WHAT);
            out.add(new Cylinder(entity.path("id").asText(), text(entity, "frame_id", WHAT),
                    number(position, "x", 0, WHAT), number(position, "y", 0, WHAT),
                    number(object(c, "size", WHAT), "x", 0, WHAT), md));
        }
        return out;
    }
}
