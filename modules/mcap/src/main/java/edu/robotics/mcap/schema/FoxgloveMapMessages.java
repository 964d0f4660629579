package edu.robotics.mcap.schema;

import java.nio.charset.StandardCharsets;
import java.util.Base64;
import java.util.Locale;

/**
 * The two Foxglove messages a localiser's output becomes, in JSON (the encoding the Foxglove schemas of
 * this library have in both formats when no protobuf writer is at hand): {@code foxglove.Grid}, a 2D map
 * of cells with one {@code int8} field {@code occupancy} (0-100 percent, -1 unknown, as
 * {@code nav_msgs/OccupancyGrid}), its bytes base64 as Foxglove's JSON schema says; and
 * {@code foxglove.PoseInFrame}, one pose of the corrected trajectory. Field names and layout are those of
 * Foxglove's schemas (foxglove/schemas, {@code Grid.proto}, {@code PoseInFrame.proto}).
 */
public final class FoxgloveMapMessages {
    public static final String GRID = "foxglove.Grid";
    public static final String POSE_IN_FRAME = "foxglove.PoseInFrame";
    public static final String SCHEMA_ENCODING = "jsonschema";
    public static final String MESSAGE_ENCODING = "json";
    /** Foxglove's NumericType INT8. */
    static final int INT8 = 2;

    private static final String TIME = "{\"type\": \"object\", \"properties\": {\"sec\": {\"type\": \"integer\","
            + " \"minimum\": 0}, \"nsec\": {\"type\": \"integer\", \"minimum\": 0, \"maximum\": 999999999}}}";
    private static final String POSE = "{\"type\": \"object\", \"properties\": {"
            + "\"position\": {\"type\": \"object\", \"properties\": {\"x\": {\"type\": \"number\"}, \"y\": {\"type\": \"number\"},"
            + " \"z\": {\"type\": \"number\"}}},"
            + " \"orientation\": {\"type\": \"object\", \"properties\": {\"x\": {\"type\": \"number\"},"
            + " \"y\": {\"type\": \"number\"}, \"z\": {\"type\": \"number\"}, \"w\": {\"type\": \"number\"}}}}}";
    private static final String GRID_SCHEMA = "{\"title\": \"foxglove.Grid\", \"description\": \"A 2D grid of data\","
            + " \"type\": \"object\", \"properties\": {\"timestamp\": " + TIME + ", \"frame_id\": {\"type\": \"string\"},"
            + " \"pose\": " + POSE + ", \"column_count\": {\"type\": \"integer\", \"minimum\": 0},"
            + " \"cell_size\": {\"type\": \"object\", \"properties\": {\"x\": {\"type\": \"number\"}, \"y\": {\"type\": \"number\"}}},"
            + " \"row_stride\": {\"type\": \"integer\", \"minimum\": 0}, \"cell_stride\": {\"type\": \"integer\", \"minimum\": 0},"
            + " \"fields\": {\"type\": \"array\", \"items\": {\"type\": \"object\", \"properties\": {"
            + "\"name\": {\"type\": \"string\"}, \"offset\": {\"type\": \"integer\", \"minimum\": 0},"
            + " \"type\": {\"type\": \"integer\"}}}},"
            + " \"data\": {\"type\": \"string\", \"contentEncoding\": \"base64\"}}}";
    private static final String POSE_IN_FRAME_SCHEMA = "{\"title\": \"foxglove.PoseInFrame\", \"description\":"
            + " \"A timestamped pose for an object or reference frame in 3D space\", \"type\": \"object\","
            + " \"properties\": {\"timestamp\": " + TIME + ", \"frame_id\": {\"type\": \"string\"}, \"pose\": " + POSE + "}}";

    private FoxgloveMapMessages() {
    }

    public static byte[] gridSchemaData() {
        return GRID_SCHEMA.getBytes(StandardCharsets.UTF_8);
    }

    public static byte[] poseInFrameSchemaData() {
        return POSE_IN_FRAME_SCHEMA.getBytes(StandardCharsets.UTF_8);
    }

    /**
     * A {@code foxglove.Grid} of occupancy values.
     *
     * @param stampNanos time, ns since the epoch
     * @param frameId    the frame the grid lies in
     * @param originXM   x of the corner of cell (0, 0), m (the grid's pose; no rotation)
     * @param originYM   y of that corner, m
     * @param cellM      cell side, m
     * @param columns    cells per row
     * @param cells      rows of cells, row 0 first: 0-100 or -1
     */
    public static byte[] encodeGrid(long stampNanos, String frameId, double originXM, double originYM, double cellM,
                                    int columns, byte[] cells) {
        String json = String.format(Locale.ROOT, "{\"timestamp\": %s, \"frame_id\": %s, \"pose\": {\"position\":"
                        + " {\"x\": %s, \"y\": %s, \"z\": 0}, \"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0, \"w\": 1}},"
                        + " \"column_count\": %d, \"cell_size\": {\"x\": %s, \"y\": %s}, \"row_stride\": %d,"
                        + " \"cell_stride\": 1, \"fields\": [{\"name\": \"occupancy\", \"offset\": 0, \"type\": %d}],"
                        + " \"data\": \"%s\"}",
                time(stampNanos), quote(frameId), num(originXM), num(originYM), columns, num(cellM), num(cellM),
                columns, INT8, Base64.getEncoder().encodeToString(cells));
        return json.getBytes(StandardCharsets.UTF_8);
    }

    /** A {@code foxglove.PoseInFrame}: the child frame's pose in the parent frame of {@code t}. */
    public static byte[] encodePoseInFrame(FoxgloveFrameTransform t) {
        String json = String.format(Locale.ROOT, "{\"timestamp\": %s, \"frame_id\": %s, \"pose\": {\"position\":"
                        + " {\"x\": %s, \"y\": %s, \"z\": %s}, \"orientation\": {\"x\": %s, \"y\": %s, \"z\": %s, \"w\": %s}}}",
                time(t.timestampNanos()), quote(t.parentFrameId()), num(t.xM()), num(t.yM()), num(t.zM()), num(t.qx()),
                num(t.qy()), num(t.qz()), num(t.qw()));
        return json.getBytes(StandardCharsets.UTF_8);
    }

    private static String time(long nanos) {
        return "{\"sec\": " + nanos / 1_000_000_000L + ", \"nsec\": " + nanos % 1_000_000_000L + "}";
    }

    private static String num(double v) {
        return Double.toString(v);
    }

    private static String quote(String s) {
        StringBuilder sb = new StringBuilder("\"");
        for (char c : s.toCharArray()) {
            if (c == '"' || c == '\\') {
                sb.append('\\').append(c);
            } else if (c < 0x20) {
                sb.append(String.format(Locale.ROOT, "\\u%04x", (int) c));
            } else {
                sb.append(c);
            }
        }
        return sb.append('"').toString();
    }
}
