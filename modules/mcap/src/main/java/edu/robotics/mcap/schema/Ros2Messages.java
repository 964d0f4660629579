package edu.robotics.mcap.schema;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

/**
 * The ROS 2 messages besides {@link Ros2LaserScan} that a {@code ros2}-profile recording carries, in
 * CDR with their {@code ros2msg} definitions (the .msg text followed by each dependency after a line
 * of 80 {@code =} and {@code MSG: pkg/Type}, as rosbag2 stores them): {@code tf2_msgs/msg/TFMessage}
 * (transforms), {@code geometry_msgs/msg/PoseStamped} (the robot pose),
 * {@code visualization_msgs/msg/MarkerArray} (objects and landmarks as cylinders),
 * {@code std_msgs/msg/String} (any other value, as JSON text) and {@code std_msgs/msg/UInt8MultiArray}
 * (raw device bytes). The Marker definition is that of ROS 2 Humble (without the texture and mesh-file
 * fields later distributions added); readers decode with the definition stored in the file.
 */
public final class Ros2Messages {

    public static final String SCHEMA_ENCODING = "ros2msg";
    public static final String MESSAGE_ENCODING = "cdr";
    public static final String TF_MESSAGE = "tf2_msgs/msg/TFMessage";
    public static final String POSE_STAMPED = "geometry_msgs/msg/PoseStamped";
    public static final String MARKER_ARRAY = "visualization_msgs/msg/MarkerArray";
    public static final String STRING = "std_msgs/msg/String";
    public static final String UINT8_MULTI_ARRAY = "std_msgs/msg/UInt8MultiArray";
    public static final String OCCUPANCY_GRID = "nav_msgs/msg/OccupancyGrid";

    /** {@code visualization_msgs/Marker} type CYLINDER. */
    public static final int MARKER_CYLINDER = 3;
    /** {@code visualization_msgs/Marker} action ADD. */
    public static final int MARKER_ADD = 0;
    /** {@code visualization_msgs/Marker} action DELETEALL: remove every marker of the topic. */
    public static final int MARKER_DELETE_ALL = 3;

    private static final String SEPARATOR = "=".repeat(80);

    private static final String HEADER = String.join("\n", "MSG: std_msgs/Header",
            "builtin_interfaces/Time stamp", "string frame_id");
    private static final String TIME = String.join("\n", "MSG: builtin_interfaces/Time", "int32 sec",
            "uint32 nanosec");
    private static final String DURATION = String.join("\n", "MSG: builtin_interfaces/Duration", "int32 sec",
            "uint32 nanosec");
    private static final String VECTOR3 = String.join("\n", "MSG: geometry_msgs/Vector3", "float64 x",
            "float64 y", "float64 z");
    private static final String POINT = String.join("\n", "MSG: geometry_msgs/Point", "float64 x", "float64 y",
            "float64 z");
    private static final String QUATERNION = String.join("\n", "MSG: geometry_msgs/Quaternion",
            "float64 x", "float64 y", "float64 z", "float64 w");
    private static final String POSE = String.join("\n", "MSG: geometry_msgs/Pose", "Point position",
            "Quaternion orientation");
    private static final String COLOR = String.join("\n", "MSG: std_msgs/ColorRGBA", "float32 r", "float32 g",
            "float32 b", "float32 a");

    private static String definition(String main, String... dependencies) {
        StringBuilder sb = new StringBuilder(main).append('\n');
        for (String d : dependencies) {
            sb.append(SEPARATOR).append('\n').append(d).append('\n');
        }
        return sb.toString();
    }

    /** {@code tf2_msgs/msg/TFMessage}. */
    public static final String TF_MESSAGE_TEXT = definition("geometry_msgs/TransformStamped[] transforms",
            String.join("\n", "MSG: geometry_msgs/TransformStamped", "std_msgs/Header header",
                    "string child_frame_id", "Transform transform"),
            HEADER, TIME,
            String.join("\n", "MSG: geometry_msgs/Transform", "Vector3 translation", "Quaternion rotation"),
            VECTOR3, QUATERNION);

    /** {@code geometry_msgs/msg/PoseStamped}. */
    public static final String POSE_STAMPED_TEXT = definition(String.join("\n", "std_msgs/Header header",
            "Pose pose"), HEADER, TIME, POSE, POINT, QUATERNION);

    /** {@code visualization_msgs/msg/MarkerArray} (Humble's Marker). */
    public static final String MARKER_ARRAY_TEXT = definition("Marker[] markers",
            String.join("\n", "MSG: visualization_msgs/Marker",
                    "int32 ARROW=0", "int32 CUBE=1", "int32 SPHERE=2", "int32 CYLINDER=3", "int32 LINE_STRIP=4",
                    "int32 LINE_LIST=5", "int32 CUBE_LIST=6", "int32 SPHERE_LIST=7", "int32 POINTS=8",
                    "int32 TEXT_VIEW_FACING=9", "int32 MESH_RESOURCE=10", "int32 TRIANGLE_LIST=11",
                    "int32 ADD=0", "int32 MODIFY=0", "int32 DELETE=2", "int32 DELETEALL=3",
                    "std_msgs/Header header", "string ns", "int32 id", "int32 type", "int32 action",
                    "geometry_msgs/Pose pose", "geometry_msgs/Vector3 scale", "std_msgs/ColorRGBA color",
                    "builtin_interfaces/Duration lifetime", "bool frame_locked", "geometry_msgs/Point[] points",
                    "std_msgs/ColorRGBA[] colors", "string text", "string mesh_resource",
                    "bool mesh_use_embedded_materials"),
            HEADER, TIME, POSE, POINT, QUATERNION, VECTOR3, COLOR, DURATION);

    /** {@code std_msgs/msg/String}. */
    public static final String STRING_TEXT = definition("string data");

    /** {@code std_msgs/msg/UInt8MultiArray}. */
    public static final String UINT8_MULTI_ARRAY_TEXT = definition(
            String.join("\n", "MultiArrayLayout layout", "uint8[] data"),
            String.join("\n", "MSG: std_msgs/MultiArrayLayout", "MultiArrayDimension[] dim", "uint32 data_offset"),
            String.join("\n", "MSG: std_msgs/MultiArrayDimension", "string label", "uint32 size", "uint32 stride"));

    /** {@code nav_msgs/msg/OccupancyGrid}. */
    public static final String OCCUPANCY_GRID_TEXT = definition(String.join("\n", "std_msgs/Header header",
            "MapMetaData info", "int8[] data"), HEADER, TIME,
            String.join("\n", "MSG: nav_msgs/MapMetaData", "builtin_interfaces/Time map_load_time", "float32 resolution",
                    "uint32 width", "uint32 height", "geometry_msgs/Pose origin"), POSE, POINT, QUATERNION);

    private Ros2Messages() {
    }

    /** The UTF-8 bytes of a definition, for the Schema record. */
    public static byte[] schemaData(String definition) {
        return definition.getBytes(StandardCharsets.UTF_8);
    }

    /**
     * One marker: a cylinder standing on the floor.
     *
     * @param ns        marker namespace
     * @param id        marker id within the namespace
     * @param frameId   frame of the position
     * @param xM        centre, m
     * @param yM        centre, m
     * @param diameterM diameter, m
     * @param heightM   height, m
     * @param rgba      colour, each 0..1
     * @param text      free text (our recorder: the exact values as JSON)
     */
    public record CylinderMarker(String ns, int id, String frameId, double xM, double yM, double diameterM,
                                 double heightM, float[] rgba, String text) {
    }

    static void header(CdrWriter w, long stampNanos, String frameId) {
        if (stampNanos < 0) {
            throw new IllegalArgumentException("ROS times are >= 0 here, got " + stampNanos + " ns");
        }
        w.int32(Math.toIntExact(stampNanos / 1_000_000_000L)).uint32(stampNanos % 1_000_000_000L).string(frameId);
    }

    static long readStamp(CdrReader r, String field) {
        long sec = r.int32(field + ".sec");
        long nanosec = r.uint32(field + ".nanosec");
        if (nanosec > 999_999_999L) {
            throw new MessageDecodeException(r.what() + ": " + field + ".nanosec out of range: " + nanosec);
        }
        return sec * 1_000_000_000L + nanosec;
    }

    /** A {@code tf2_msgs/msg/TFMessage} with these transforms. */
    public static byte[] encodeTf(List<FoxgloveFrameTransform> transforms) {
        CdrWriter w = new CdrWriter();
        w.int32(transforms.size());
        for (FoxgloveFrameTransform t : transforms) {
            header(w, t.timestampNanos(), t.parentFrameId());
            w.string(t.childFrameId());
            w.float64(t.xM()).float64(t.yM()).float64(t.zM());
            w.float64(t.qx()).float64(t.qy()).float64(t.qz()).float64(t.qw());
        }
        return w.toByteArray();
    }

    /**
     * The transforms of a {@code tf2_msgs/msg/TFMessage}.
     *
     * @throws MessageDecodeException if the data is malformed
     */
    public static List<FoxgloveFrameTransform> decodeTf(byte[] cdr) {
        CdrReader r = new CdrReader(cdr, TF_MESSAGE);
        int n = r.sequenceLength("transforms");
        List<FoxgloveFrameTransform> out = new ArrayList<>(n);
        for (int i = 0; i < n; i++) {
            String at = "transforms[" + i + "]";
            long stamp = readStamp(r, at + ".header.stamp");
            String parent = r.string(at + ".header.frame_id");
            String child = r.string(at + ".child_frame_id");
            out.add(new FoxgloveFrameTransform(Math.max(0, stamp), parent, child, r.float64(at + ".translation.x"),
                    r.float64(at + ".translation.y"), r.float64(at + ".translation.z"), r.float64(at + ".rotation.x"),
                    r.float64(at + ".rotation.y"), r.float64(at + ".rotation.z"), r.float64(at + ".rotation.w")));
        }
        return out;
    }

    /**
     * A {@code geometry_msgs/msg/PoseStamped}: the pose of {@code pose.childFrameId()} in
     * {@code pose.parentFrameId()} (the header's frame), as a transform.
     */
    public static byte[] encodePoseStamped(FoxgloveFrameTransform pose) {
        CdrWriter w = new CdrWriter();
        header(w, pose.timestampNanos(), pose.parentFrameId());
        w.float64(pose.xM()).float64(pose.yM()).float64(pose.zM());
        w.float64(pose.qx()).float64(pose.qy()).float64(pose.qz()).float64(pose.qw());
        return w.toByteArray();
    }

    /**
     * A {@code geometry_msgs/msg/PoseStamped} as a transform from the header's frame to
     * {@code childFrame}.
     *
     * @throws MessageDecodeException if the data is malformed
     */
    public static FoxgloveFrameTransform decodePoseStamped(byte[] cdr, String childFrame) {
        CdrReader r = new CdrReader(cdr, POSE_STAMPED);
        long stamp = readStamp(r, "header.stamp");
        String frame = r.string("header.frame_id");
        return new FoxgloveFrameTransform(Math.max(0, stamp), frame, childFrame, r.float64("pose.position.x"),
                r.float64("pose.position.y"), r.float64("pose.position.z"), r.float64("pose.orientation.x"),
                r.float64("pose.orientation.y"), r.float64("pose.orientation.z"), r.float64("pose.orientation.w"));
    }

    /**
     * A {@code visualization_msgs/msg/MarkerArray}: a DELETEALL marker (clears what the topic showed),
     * then one ADD cylinder per marker, all with lifetime 0 (until replaced).
     */
    public static byte[] encodeMarkers(long stampNanos, String clearFrame, List<CylinderMarker> markers) {
        CdrWriter w = new CdrWriter();
        w.int32(markers.size() + 1);
        marker(w, stampNanos, clearFrame, "", 0, MARKER_DELETE_ALL, 0, 0, 0, 0, 0, new float[4], "");
        for (CylinderMarker m : markers) {
            marker(w, stampNanos, m.frameId(), m.ns(), m.id(), MARKER_ADD, m.xM(), m.yM(), m.diameterM(),
                    m.heightM(), m.heightM() / 2, m.rgba(), m.text());
        }
        return w.toByteArray();
    }

    private static void marker(CdrWriter w, long stampNanos, String frame, String ns, int id, int action, double x,
                               double y, double diameter, double height, double z, float[] rgba, String text) {
        header(w, stampNanos, frame);
        w.string(ns).int32(id).int32(MARKER_CYLINDER).int32(action);
        w.float64(x).float64(y).float64(z).float64(0).float64(0).float64(0).float64(1); // pose
        w.float64(diameter).float64(diameter).float64(height); // scale
        w.float32(rgba[0]).float32(rgba[1]).float32(rgba[2]).float32(rgba[3]);
        w.int32(0).uint32(0); // lifetime 0: until replaced
        w.bool(false); // frame_locked
        w.int32(0); // points
        w.int32(0); // colors
        w.string(text);
        w.string(""); // mesh_resource
        w.bool(false); // mesh_use_embedded_materials
    }

    /** A {@code std_msgs/msg/String}. */
    /**
     * A {@code nav_msgs/msg/OccupancyGrid}: cells row by row from the origin's row, 0-100 or -1.
     *
     * @param originXM x of the corner of cell (0, 0), m
     */
    public static byte[] encodeOccupancyGrid(long stampNanos, String frameId, double originXM, double originYM,
                                             double cellM, int columns, int rows, byte[] cells) {
        CdrWriter w = new CdrWriter();
        header(w, stampNanos, frameId);
        w.int32(Math.toIntExact(stampNanos / 1_000_000_000L)).uint32(stampNanos % 1_000_000_000L);
        w.float32((float) cellM).uint32(columns).uint32(rows);
        w.float64(originXM).float64(originYM).float64(0);
        w.float64(0).float64(0).float64(0).float64(1);
        w.uint8Sequence(cells);
        return w.toByteArray();
    }

    public static byte[] encodeString(String data) {
        return new CdrWriter().string(data).toByteArray();
    }

    /**
     * The text of a {@code std_msgs/msg/String}.
     *
     * @throws MessageDecodeException if the data is malformed
     */
    public static String decodeString(byte[] cdr) {
        return new CdrReader(cdr, STRING).string("data");
    }

    /** A {@code std_msgs/msg/UInt8MultiArray} holding {@code data} (empty layout). */
    public static byte[] encodeBytes(byte[] data) {
        return new CdrWriter().int32(0).uint32(0).uint8Sequence(data).toByteArray();
    }

    /**
     * The bytes of a {@code std_msgs/msg/UInt8MultiArray} (its layout is read and ignored).
     *
     * @throws MessageDecodeException if the data is malformed
     */
    public static byte[] decodeBytes(byte[] cdr) {
        CdrReader r = new CdrReader(cdr, UINT8_MULTI_ARRAY);
        int dims = r.sequenceLength("layout.dim");
        for (int i = 0; i < dims; i++) {
            r.string("layout.dim[" + i + "].label");
            r.uint32("layout.dim[" + i + "].size");
            r.uint32("layout.dim[" + i + "].stride");
        }
        r.uint32("layout.data_offset");
        return r.uint8Sequence("data");
    }
}
