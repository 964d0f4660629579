package edu.robotics.recording;

import edu.robotics.framework.data.DeviceBytes;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.LocalisedPose;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.OccupancyGrid;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.mcap.schema.FoxgloveFrameTransform;
import edu.robotics.mcap.schema.FoxgloveLaserScan;
import edu.robotics.mcap.schema.FoxgloveMapMessages;
import edu.robotics.mcap.schema.FoxgloveProtobuf;
import edu.robotics.mcap.schema.FoxgloveSceneUpdate;
import edu.robotics.mcap.schema.LaserScanMessage;
import edu.robotics.mcap.schema.ProtobufSchemas;
import edu.robotics.mcap.schema.Ros2LaserScan;
import edu.robotics.mcap.schema.Ros2Messages;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Collections;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Objects;

/**
 * The one place that decides how the collaboration space's posts become messages: for each post the
 * channel (topic, schema name, schema encoding and data, message encoding, metadata) and the message
 * bytes, in the chosen {@link Format} and {@link Encoding}. The flight recorder writes what it returns
 * into an MCAP file; a live server (Foxglove WebSocket) can advertise the same channels and send the
 * same bytes, so the two never disagree on topics, schemas or encodings. Independent of the MCAP
 * writer: it returns plain channel descriptions and bytes.
 *
 * <p>Channels: one per key name, value type and posting module; ids are numbered 1, 2, ... in order of
 * first use. Times are on the Unix epoch: clock time plus the clock's epoch offset, clamped at 0.
 *
 * <table>
 * <caption>What each post becomes</caption>
 * <tr><th>value</th><th>foxglove, json</th><th>foxglove, protobuf</th><th>ros2 (cdr)</th></tr>
 * <tr><td>laser scan</td><td>{@code foxglove.LaserScan} (0 for no distance, exact states in an
 * extension)</td><td>{@code foxglove.LaserScan} (REP 117 NaN/Inf)</td><td>{@code sensor_msgs/msg/LaserScan}
 * (REP 117)</td></tr>
 * <tr><td>the laser mounting, before the first scan of each frame</td><td colspan="2">
 * {@code foxglove.FrameTransform} {@code base_link -> frame} on {@code transforms/<frame>}</td>
 * <td>{@code tf2_msgs/msg/TFMessage} on {@code /tf_static}</td></tr>
 * <tr><td>pose</td><td colspan="2">{@code foxglove.FrameTransform} {@code world -> base_link} (other
 * keys: {@code world -> key_name})</td><td>{@code geometry_msgs/msg/PoseStamped}; the robot pose also
 * on {@code /tf}</td></tr>
 * <tr><td>detected objects</td><td colspan="2">{@code foxglove.SceneUpdate} cylinders (JSON in both)</td>
 * <td>{@code visualization_msgs/msg/MarkerArray}</td></tr>
 * <tr><td>the localiser's pose ({@code localiser/pose}), with a localiser</td><td colspan="2">the record as JSON;
 * {@code foxglove.FrameTransform} {@code map -> odom} on {@code localiser/map_to_odom}; {@code foxglove.PoseInFrame}
 * (the corrected trajectory) on {@code localiser/trajectory}</td><td>the same JSON as {@code std_msgs/msg/String};
 * {@code map -> odom} on {@code /tf}; {@code geometry_msgs/msg/PoseStamped} on {@code /localiser/trajectory}</td></tr>
 * <tr><td>the localiser's map ({@code localiser/map})</td><td colspan="2">{@code foxglove.Grid}, int8 occupancy
 * (JSON in both)</td><td>{@code nav_msgs/msg/OccupancyGrid}</td></tr>
 * <tr><td>landmarks, task events, health, sonar, any record</td><td colspan="2">JSON
 * ({@link PostEncoding})</td><td>{@code std_msgs/msg/String} holding the same JSON (landmarks:
 * MarkerArray)</td></tr>
 * <tr><td>viewer scenes, made by the catalogue (foxglove format only)</td><td colspan="2">{@code foxglove.SceneUpdate}
 * on {@value #LANDMARK_SCENE_TOPIC} (a cylinder per landmark) and {@value #TRAJECTORY_SCENE_TOPIC} (the
 * path of {@code robot/pose} as a line strip, at most once a second)</td><td>(landmarks are MarkerArrays)</td></tr>
 * <tr><td>device bytes</td><td colspan="2">schemaless {@code application/octet-stream}</td>
 * <td>{@code std_msgs/msg/UInt8MultiArray}</td></tr>
 * </table>
 *
 * <p>In the ros2 format topics are absolute ROS names ({@code /laser/scan}; characters ROS does not
 * allow become {@code _}), every channel is CDR with a {@code ros2msg} schema and carries
 * {@code offered_qos_profiles}, and the file's profile is {@code ros2}. Not thread-safe: each consumer
 * (recorder, live server) uses its own instance from its own thread.
 */
public final class ChannelCatalogue {

    /** Parent frame of recorded robot poses without a localiser: the frame {@code MapVector}s call {@code world}. */
    public static final String WORLD_FRAME = "world";
    /** Topic of the {@code map -> odom} transform (foxglove format). */
    public static final String MAP_TO_ODOM_TOPIC = "localiser/map_to_odom";
    /** Topic of the corrected trajectory ({@code foxglove.PoseInFrame} in the map frame). */
    public static final String TRAJECTORY_TOPIC = "localiser/trajectory";
    /** Child frame of the robot pose, parent of the laser frames. */
    public static final String BASE_FRAME = "base_link";
    /** Topic prefix of the laser mounting transforms (foxglove format). */
    public static final String TRANSFORM_TOPIC_PREFIX = "transforms/";
    /** ROS topic of the robot pose transform. */
    public static final String ROS_TF = "/tf";
    /** ROS topic of the laser mounting transforms (latched). */
    public static final String ROS_TF_STATIC = "/tf_static";
    /** Who the recorder's own channels (mounting transforms, viewer scenes) name as their source. */
    static final String RECORDER = "recorder";
    /** Every landmark so far as a cylinder (foxglove format), for the 3D panel; entities by landmark id. */
    public static final String LANDMARK_SCENE_TOPIC = "scene/landmarks";
    /** The path the robot drove ({@code robot/pose}) as a line strip in the world frame (foxglove format). */
    public static final String TRAJECTORY_SCENE_TOPIC = "scene/trajectory";
    /** A new trajectory point once the robot moved this far from the last one, m (at first; see below). */
    static final double TRAJECTORY_STEP_M = 0.05;
    /**
     * The trajectory keeps at most this many points: when it is full every second point goes and the
     * step doubles, so the whole path stays drawn, at a coarser spacing the longer it is, and a scene
     * message never grows beyond about 20 KB (one a second, in the recording and to every viewer; an
     * hour's soak showed the recording's rate doubling over half an hour with a path of 4000 points).
     */
    static final int TRAJECTORY_POINTS = 1000;
    /** The trajectory scene is written at most once per this much log time. */
    static final long TRAJECTORY_PERIOD_NANOS = 1_000_000_000L;

    /** The message family. */
    public enum Format {
        /** Foxglove schemas (and JSON for the rest); profile {@code ""}. */
        FOXGLOVE(""),
        /** ROS 2 messages in CDR; profile {@code ros2}, for rosbag2 and ROS tooling. */
        ROS2("ros2");

        private final String profile;

        Format(String profile) {
            this.profile = profile;
        }

        /** The MCAP header profile of files in this format. */
        public String profile() {
            return profile;
        }

        /** The format named {@code foxglove} or {@code ros2} (case-insensitive). */
        public static Format of(String name) {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        }
    }

    /** How the Foxglove schemas are encoded (the ros2 format is always CDR). */
    public enum Encoding {
        /** JSON with JSON Schemas: readable anywhere, exact reading states, invalid readings drawn at 0. */
        JSON,
        /** protobuf with FileDescriptorSets (the Foxglove SDK's default): smaller, faster, NaN/Inf kept. */
        PROTOBUF;

        /** The encoding named {@code json} or {@code protobuf} (case-insensitive). */
        public static Encoding of(String name) {
            return valueOf(name.trim().toUpperCase(Locale.ROOT));
        }
    }

    /**
     * What the catalogue produces.
     *
     * @param format     message family
     * @param encoding   encoding of the Foxglove schemas (ignored for ros2)
     * @param laserMount    pose of the laser on the robot ({@code base_link}), mm and rad, for scans that carry
     *                      none (or for every scan with {@code overrideMount})
     * @param style         how objects are drawn
     * @param overrideMount whether {@code laserMount} replaces the mount the scans carry (the deprecated
     *                      {@code --record-laser-mount})
     * @param localised     whether a localiser runs: the robot pose is then {@code odom -> base_link} under
     *                      {@code map -> odom} (REP 105), else {@code world -> base_link}
     */
    public record Settings(Format format, Encoding encoding, Pose2D laserMount, FoxgloveSceneUpdate.Style style,
                           boolean overrideMount, boolean localised) {
        /**
         * Foxglove schemas as protobuf (readings without a distance are not drawn by the viewers; see
         * docs/recordings.md), laser 160 mm ahead of the centre (P3AT).
         */
        public static final Settings DEFAULT = new Settings(Format.FOXGLOVE, Encoding.PROTOBUF,
                new Pose2D(160, 0, 0), FoxgloveSceneUpdate.Style.DEFAULT);

        /** Scans' own mounts, no localiser. */
        public Settings(Format format, Encoding encoding, Pose2D laserMount, FoxgloveSceneUpdate.Style style) {
            this(format, encoding, laserMount, style, false, false);
        }

        public Settings {
            Objects.requireNonNull(format, "format");
            Objects.requireNonNull(encoding, "encoding");
            Objects.requireNonNull(laserMount, "laserMount");
            Objects.requireNonNull(style, "style");
        }

        public Settings withFormat(Format v) {
            return new Settings(v, encoding, laserMount, style, overrideMount, localised);
        }

        public Settings withEncoding(Encoding v) {
            return new Settings(format, v, laserMount, style, overrideMount, localised);
        }

        /** The mount for scans that carry none. */
        public Settings withLaserMount(Pose2D v) {
            return new Settings(format, encoding, v, style, overrideMount, localised);
        }

        /** A mount that replaces the one every scan carries (the deprecated {@code --record-laser-mount}). */
        public Settings withMountOverride(Pose2D v) {
            return new Settings(format, encoding, v, style, true, localised);
        }

        /** With or without a localiser in the system (REP 105 frames). */
        public Settings withLocalised(boolean v) {
            return new Settings(format, encoding, laserMount, style, overrideMount, v);
        }

        /** The parent frame of the robot's odometric pose: {@code odom} under a localiser, else {@code world}. */
        public String odometryFrame() {
            return localised ? LocalisedPose.ODOM_FRAME : WORLD_FRAME;
        }

        /** The fixed frame objects and landmarks are in: {@code map} under a localiser, else {@code world}. */
        public String fixedFrame() {
            return localised ? LocalisedPose.MAP_FRAME : WORLD_FRAME;
        }
    }

    /**
     * A channel, as an MCAP file registers it or a live server advertises it.
     *
     * @param id              1, 2, ... in order of first use
     * @param topic           topic name
     * @param schemaName      schema name, {@code ""} for a schemaless channel
     * @param schemaEncoding  {@code jsonschema}, {@code protobuf}, {@code ros2msg} or {@code ""}
     * @param schemaData      the schema (JSON Schema text, FileDescriptorSet, .msg text); empty when schemaless
     * @param messageEncoding {@code json}, {@code protobuf}, {@code cdr} or {@code application/octet-stream}
     * @param metadata        channel metadata ({@code source}, {@code java_type}, ...)
     */
    public record Channel(int id, String topic, String schemaName, String schemaEncoding, byte[] schemaData,
                          String messageEncoding, Map<String, String> metadata) {
        public Channel {
            metadata = Collections.unmodifiableMap(new LinkedHashMap<>(metadata));
        }
    }

    /**
     * One message to write or send.
     *
     * @param channel      its channel
     * @param logTimeNanos log (and publish) time, Unix epoch nanoseconds
     * @param data         the serialised message
     */
    public record Message(Channel channel, long logTimeNanos, byte[] data) {
    }

    private record ChannelKey(String topic, Class<?> type, String source) {
    }

    /** Schema and encoding of a channel before it has an id. */
    private record Spec(String schemaName, String schemaEncoding, byte[] schemaData, String messageEncoding,
                        Map<String, String> metadata) {
    }

    private final Settings settings;
    private final long epochOffsetNanos;
    private final Map<ChannelKey, Channel> channels = new LinkedHashMap<>();
    private final Map<String, byte[]> schemaCache = new HashMap<>();
    /** The mount last written for each laser frame. */
    private final Map<String, Pose2D> mounts = new HashMap<>();
    private final double[] pathX = new double[TRAJECTORY_POINTS];
    private final double[] pathY = new double[TRAJECTORY_POINTS];
    private double pathStepM = TRAJECTORY_STEP_M;
    private int pathPoints;
    private long lastTrajectoryNanos = Long.MIN_VALUE;

    /** @param epochOffsetNanos wall-clock time of clock time 0 ({@code Clock.epochOffsetNanos()}) */
    public ChannelCatalogue(Settings settings, long epochOffsetNanos) {
        this.settings = Objects.requireNonNull(settings, "settings");
        this.epochOffsetNanos = epochOffsetNanos;
    }

    public Settings settings() {
        return settings;
    }

    /** The MCAP profile of files written from this catalogue. */
    public String profile() {
        return settings.format().profile();
    }

    /** Every channel used so far, in order of first use. */
    public List<Channel> channels() {
        return List.copyOf(channels.values());
    }

    /** Clock time to epoch nanoseconds, clamped at 0 (MCAP times are unsigned). */
    public long epochNanos(long clockNanos) {
        return Math.max(0, epochOffsetNanos + clockNanos);
    }

    private boolean ros2() {
        return settings.format() == Format.ROS2;
    }

    private boolean protobuf() {
        return settings.format() == Format.FOXGLOVE && settings.encoding() == Encoding.PROTOBUF;
    }

    /**
     * The messages of one post, in the order to write them: a scan of a laser frame not seen before is
     * preceded by that frame's mounting transform, stamped with the scan's acquisition time so that a
     * viewer can place the very first scan.
     *
     * @throws RuntimeException (e.g. {@code IllegalArgumentException}) when the value cannot be encoded
     */
    public List<Message> translate(Post<?> post) {
        Object v = post.value();
        String key = post.key().name();
        long logTime = epochNanos(post.timeNanos());
        List<Message> out = new ArrayList<>(2);
        if (v instanceof LaserRangeScanData scan) {
            long t = epochNanos(scan.acquisitionNanos());
            Pose2D mount = settings.overrideMount() ? settings.laserMount() : scan.mount().orElse(settings.laserMount());
            if (!mount.equals(mounts.put(scan.frameId(), mount))) {
                out.add(mount(scan.frameId(), mount, Math.min(t, logTime)));
            }
            out.add(scan(post, scan, t, logTime));
        } else if (v instanceof LocalisedPose localised) {
            localisation(post, localised, logTime, out);
        } else if (v instanceof OccupancyGrid grid) {
            out.add(grid(post, grid));
        } else if (v instanceof Pose2D pose) {
            pose(post, key, pose, logTime, out);
        } else if (v instanceof MapVectors objects) {
            out.add(objects(post, objects, logTime));
        } else if (v instanceof MapLandmark landmark && ros2()) {
            out.add(landmark(post, landmark, logTime));
        } else if (v instanceof MapLandmark landmark) {
            out.add(generic(post, v, logTime));
            out.add(landmarkScene(landmark, logTime));
        } else if (v instanceof DeviceBytes bytes) {
            long readTime = epochNanos(bytes.timeNanos()); // the time of the read, not of the post
            Map<String, String> meta = Map.of("device", bytes.device());
            out.add(ros2()
                    ? new Message(channel(post, ros2Spec(Ros2Messages.UINT8_MULTI_ARRAY, Ros2Messages.UINT8_MULTI_ARRAY_TEXT,
                            meta)), readTime, Ros2Messages.encodeBytes(bytes.data()))
                    : new Message(channel(post, new Spec("", "", new byte[0], DeviceBytes.MESSAGE_ENCODING, meta)),
                            readTime, bytes.data()));
        } else {
            out.add(generic(post, v, logTime));
        }
        return out;
    }

    private Message mount(String frame, Pose2D laserMount, long t) {
        FoxgloveFrameTransform mount = ScanMessages.transform(t, BASE_FRAME, frame, laserMount);
        if (ros2()) {
            Map<String, String> latched = Map.of("offered_qos_profiles", LATCHED_QOS);
            Channel c = channel(ROS_TF_STATIC, Pose2D.class, RECORDER,
                    new Spec(Ros2Messages.TF_MESSAGE, Ros2Messages.SCHEMA_ENCODING,
                            schema(Ros2Messages.TF_MESSAGE_TEXT), Ros2Messages.MESSAGE_ENCODING, latched));
            return new Message(c, t, Ros2Messages.encodeTf(List.of(mount)));
        }
        Channel c = channel(TRANSFORM_TOPIC_PREFIX + frame, Pose2D.class, RECORDER, transformSpec());
        return new Message(c, t, encodeTransform(mount));
    }

    private Message scan(Post<?> post, LaserRangeScanData scan, long t, long logTime) {
        if (ros2()) {
            LaserScanMessage m = ScanMessages.toMessage(scan, t, false);
            return new Message(channel(post, new Spec(Ros2LaserScan.SCHEMA_NAME, Ros2LaserScan.SCHEMA_ENCODING,
                    Ros2LaserScan.schemaData(), Ros2LaserScan.MESSAGE_ENCODING, ros2Metadata(Map.of()))), logTime,
                    Ros2LaserScan.encode(m));
        }
        if (protobuf()) {
            LaserScanMessage m = ScanMessages.toMessage(scan, t, false);
            return new Message(channel(post, new Spec(FoxgloveProtobuf.LASER_SCAN, ProtobufSchemas.SCHEMA_ENCODING,
                    protobufSchema(FoxgloveProtobuf.LASER_SCAN), ProtobufSchemas.MESSAGE_ENCODING,
                    Map.of("invalid_range_value", "REP 117: +Inf no return, -Inf too close, NaN error"))),
                    logTime, FoxgloveProtobuf.encodeLaserScan(m));
        }
        LaserScanMessage m = ScanMessages.toMessage(scan, t, true);
        return new Message(channel(post, new Spec(FoxgloveLaserScan.SCHEMA_NAME, FoxgloveLaserScan.SCHEMA_ENCODING,
                FoxgloveLaserScan.schemaData(), FoxgloveLaserScan.MESSAGE_ENCODING,
                FoxgloveLaserScan.channelMetadata())), logTime, FoxgloveLaserScan.encode(m));
    }

    /** The transform a pose is recorded as: {@code robot/pose} as world to base_link, else world to key_name. */
    public static FoxgloveFrameTransform poseTransform(String key, Pose2D pose, long epochNanos) {
        return poseTransform(WORLD_FRAME, key, pose, epochNanos);
    }

    /** The same under another parent frame ({@code odom} when a localiser runs). */
    public static FoxgloveFrameTransform poseTransform(String parent, String key, Pose2D pose, long epochNanos) {
        String child = key.equals(Pose2D.ROBOT_POSE.name()) ? BASE_FRAME : key.replace('/', '_');
        return ScanMessages.transform(epochNanos, parent, child, pose);
    }

    private void pose(Post<?> post, String key, Pose2D pose, long t, List<Message> out) {
        FoxgloveFrameTransform tf = poseTransform(settings.odometryFrame(), key, pose, t);
        if (!ros2()) {
            out.add(new Message(channel(post, transformSpec()), t, encodeTransform(tf)));
            if (key.equals(Pose2D.ROBOT_POSE.name()) && !settings.localised()) {
                // with a localiser the drawn path is the corrected one (localisation): the odometry's drifts
                trajectory(pose, t, WORLD_FRAME, out);
            }
            return;
        }
        out.add(new Message(channel(post, ros2Spec(Ros2Messages.POSE_STAMPED, Ros2Messages.POSE_STAMPED_TEXT,
                Map.of())), t, Ros2Messages.encodePoseStamped(tf)));
        if (key.equals(Pose2D.ROBOT_POSE.name())) {
            Channel c = channel(ROS_TF, Pose2D.class, post.source(),
                    ros2Spec(Ros2Messages.TF_MESSAGE, Ros2Messages.TF_MESSAGE_TEXT, Map.of()));
            out.add(new Message(c, t, Ros2Messages.encodeTf(List.of(tf))));
        }
    }

    /**
     * A localiser's result: the record itself (JSON, for tools), the {@code map -> odom} transform (which
     * hangs the odometry under the map, so a viewer draws every scan where the localiser put it) and the
     * corrected robot pose as a pose in the map frame (the trajectory).
     */
    private void localisation(Post<?> post, LocalisedPose l, long logTime, List<Message> out) {
        out.add(generic(post, l, logTime));
        long t = epochNanos(l.timeNanos());
        FoxgloveFrameTransform correction = ScanMessages.transform(t, LocalisedPose.MAP_FRAME, LocalisedPose.ODOM_FRAME,
                l.mapToOdom());
        FoxgloveFrameTransform trajectory = ScanMessages.transform(t, LocalisedPose.MAP_FRAME, BASE_FRAME, l.mapPose());
        if (ros2()) {
            Channel tf = channel(ROS_TF, Pose2D.class, post.source(),
                    ros2Spec(Ros2Messages.TF_MESSAGE, Ros2Messages.TF_MESSAGE_TEXT, Map.of()));
            out.add(new Message(tf, logTime, Ros2Messages.encodeTf(List.of(correction))));
            out.add(new Message(channel(TRAJECTORY_TOPIC, Pose2D.class, post.source(), ros2Spec(
                    Ros2Messages.POSE_STAMPED, Ros2Messages.POSE_STAMPED_TEXT, Map.of())), logTime,
                    Ros2Messages.encodePoseStamped(trajectory)));
            return;
        }
        out.add(new Message(channel(MAP_TO_ODOM_TOPIC, Pose2D.class, post.source(), transformSpec()), logTime,
                encodeTransform(correction)));
        Spec poseSpec = protobuf()
                ? new Spec(FoxgloveProtobuf.POSE_IN_FRAME, ProtobufSchemas.SCHEMA_ENCODING,
                        protobufSchema(FoxgloveProtobuf.POSE_IN_FRAME), ProtobufSchemas.MESSAGE_ENCODING, Map.of())
                : new Spec(FoxgloveMapMessages.POSE_IN_FRAME, FoxgloveMapMessages.SCHEMA_ENCODING,
                        schema(new String(FoxgloveMapMessages.poseInFrameSchemaData(), StandardCharsets.UTF_8)),
                        FoxgloveMapMessages.MESSAGE_ENCODING, Map.of());
        out.add(new Message(channel(TRAJECTORY_TOPIC, Pose2D.class, post.source(), poseSpec), logTime,
                protobuf() ? FoxgloveProtobuf.encodePoseInFrame(trajectory)
                        : FoxgloveMapMessages.encodePoseInFrame(trajectory)));
        trajectory(l.mapPose(), logTime, LocalisedPose.MAP_FRAME, out);
    }

    /** A map snapshot as {@code foxglove.Grid} (JSON) or {@code nav_msgs/msg/OccupancyGrid}. */
    private Message grid(Post<?> post, OccupancyGrid g) {
        long t = epochNanos(g.timeNanos());
        byte[] cells = g.cells();
        if (ros2()) {
            return new Message(channel(post, ros2Spec(Ros2Messages.OCCUPANCY_GRID, Ros2Messages.OCCUPANCY_GRID_TEXT,
                    Map.of())), t, Ros2Messages.encodeOccupancyGrid(t, g.frameId(), g.originXMm() / 1000,
                    g.originYMm() / 1000, g.resolutionMm() / 1000, g.columns(), g.rows(), cells));
        }
        return new Message(channel(post, new Spec(FoxgloveMapMessages.GRID, FoxgloveMapMessages.SCHEMA_ENCODING,
                schema(new String(FoxgloveMapMessages.gridSchemaData(), StandardCharsets.UTF_8)),
                FoxgloveMapMessages.MESSAGE_ENCODING, Map.of())), t, FoxgloveMapMessages.encodeGrid(t, g.frameId(),
                g.originXMm() / 1000, g.originYMm() / 1000, g.resolutionMm() / 1000, g.columns(), cells));
    }

    private Spec transformSpec() {
        return protobuf()
                ? new Spec(FoxgloveProtobuf.FRAME_TRANSFORM, ProtobufSchemas.SCHEMA_ENCODING,
                        protobufSchema(FoxgloveProtobuf.FRAME_TRANSFORM), ProtobufSchemas.MESSAGE_ENCODING, Map.of())
                : new Spec(FoxgloveFrameTransform.SCHEMA_NAME, FoxgloveFrameTransform.SCHEMA_ENCODING,
                        FoxgloveFrameTransform.schemaData(), FoxgloveFrameTransform.MESSAGE_ENCODING, Map.of());
    }

    private byte[] encodeTransform(FoxgloveFrameTransform t) {
        return protobuf() ? FoxgloveProtobuf.encodeFrameTransform(t) : t.encode();
    }

    private Message objects(Post<?> post, MapVectors objects, long logTime) {
        long t = epochNanos(objects.acquisitionNanos());
        List<MapVector> vectors = objects.vectors();
        if (ros2()) {
            List<Ros2Messages.CylinderMarker> markers = new ArrayList<>();
            for (int i = 0; i < vectors.size(); i++) {
                markers.add(marker("objects", i, ScanMessages.cylinder("object-" + i, vectors.get(i))));
            }
            String frame = vectors.isEmpty() ? settings.fixedFrame() : vectors.get(0).frameId();
            return new Message(channel(post, ros2Spec(Ros2Messages.MARKER_ARRAY, Ros2Messages.MARKER_ARRAY_TEXT,
                    Map.of())), logTime, Ros2Messages.encodeMarkers(t, frame, markers));
        }
        List<FoxgloveSceneUpdate.Cylinder> cylinders = new ArrayList<>();
        for (int i = 0; i < vectors.size(); i++) {
            cylinders.add(ScanMessages.cylinder("object-" + i, vectors.get(i)));
        }
        return new Message(channel(post, new Spec(FoxgloveSceneUpdate.SCHEMA_NAME, FoxgloveSceneUpdate.SCHEMA_ENCODING,
                FoxgloveSceneUpdate.schemaData(), FoxgloveSceneUpdate.MESSAGE_ENCODING, Map.of())), logTime,
                FoxgloveSceneUpdate.encode(cylinders, t, settings.style()));
    }

    private Spec sceneSpec() {
        return new Spec(FoxgloveSceneUpdate.SCHEMA_NAME, FoxgloveSceneUpdate.SCHEMA_ENCODING,
                FoxgloveSceneUpdate.schemaData(), FoxgloveSceneUpdate.MESSAGE_ENCODING, Map.of());
    }

    /** A landmark as a green cylinder entity of its own id: the 3D panel keeps every one posted. */
    private Message landmarkScene(MapLandmark l, long t) {
        FoxgloveSceneUpdate.Style s = settings.style();
        FoxgloveSceneUpdate.Cylinder c = new FoxgloveSceneUpdate.Cylinder("landmark/" + l.id(), settings.fixedFrame(), l.xM(),
                l.yM(), 2 * l.radiusM(), Map.of("id", l.id(), "label", l.label()));
        return new Message(channel(LANDMARK_SCENE_TOPIC, MapLandmark.class, RECORDER, sceneSpec()), t,
                FoxgloveSceneUpdate.encodeAdded(List.of(c), t,
                        new FoxgloveSceneUpdate.Style(s.heightM(), 0.1, 0.8, 0.2, s.a())));
    }

    /**
     * Adds the robot pose to the driven path (a point every {@value #TRAJECTORY_STEP_M} m) and writes the
     * path, at most once per second of log time, as one line-strip entity in {@code frame}: the odometry's
     * {@code world}, or with a localiser the corrected poses in {@code map}.
     */
    private void trajectory(Pose2D pose, long t, String frame, List<Message> out) {
        double x = pose.xMm() / 1000;
        double y = pose.yMm() / 1000;
        boolean moved = pathPoints == 0
                || Math.hypot(x - pathX[pathPoints - 1], y - pathY[pathPoints - 1]) >= pathStepM;
        if (moved) {
            if (pathPoints == TRAJECTORY_POINTS) {
                // thin the whole path rather than forget its start: keep points 0, 2, 4, ...
                int kept = 0;
                for (int i = 0; i < pathPoints; i += 2) {
                    pathX[kept] = pathX[i];
                    pathY[kept] = pathY[i];
                    kept++;
                }
                pathPoints = kept;
                pathStepM *= 2;
            }
            pathX[pathPoints] = x;
            pathY[pathPoints] = y;
            pathPoints++;
        }
        if (moved && (lastTrajectoryNanos == Long.MIN_VALUE || t - lastTrajectoryNanos >= TRAJECTORY_PERIOD_NANOS)) {
            lastTrajectoryNanos = t;
            out.add(new Message(channel(TRAJECTORY_SCENE_TOPIC, Pose2D.class, RECORDER, sceneSpec()), t,
                    FoxgloveSceneUpdate.encodeLineStrip("trajectory", frame, pathX, pathY, pathPoints, t, 0.03,
                            new FoxgloveSceneUpdate.Style(0, 0.2, 0.5, 1.0, 1.0))));
        }
    }

    private Ros2Messages.CylinderMarker marker(String ns, int id, FoxgloveSceneUpdate.Cylinder c) {
        FoxgloveSceneUpdate.Style s = settings.style();
        StringBuilder json = new StringBuilder("{");
        c.metadata().forEach((k, val) -> json.append(json.length() > 1 ? ", " : "").append('"').append(k)
                .append("\": ").append(val));
        json.append('}');
        return new Ros2Messages.CylinderMarker(ns, id, c.frameId(), c.xM(), c.yM(), c.diameterM(), s.heightM(),
                new float[] {(float) s.r(), (float) s.g(), (float) s.b(), (float) s.a()}, json.toString());
    }

    private Message landmark(Post<?> post, MapLandmark l, long t) {
        FoxgloveSceneUpdate.Style s = settings.style();
        String text = new String(PostEncoding.encode(l), StandardCharsets.UTF_8);
        Ros2Messages.CylinderMarker m = new Ros2Messages.CylinderMarker("landmarks/" + l.id(), 0,
                settings.fixedFrame(), l.xM(), l.yM(), 2 * l.radiusM(), s.heightM(),
                new float[] {0.1f, 0.8f, 0.2f, (float) s.a()}, text);
        return new Message(channel(post, ros2Spec(Ros2Messages.MARKER_ARRAY, Ros2Messages.MARKER_ARRAY_TEXT,
                Map.of())), t, Ros2Messages.encodeMarkers(t, settings.fixedFrame(), List.of(m)));
    }

    private Message generic(Post<?> post, Object v, long t) {
        byte[] json = PostEncoding.encode(v);
        PostEncoding.JsonSchema schema = PostEncoding.schemaFor(post.key().type());
        if (ros2()) {
            return new Message(channel(post, ros2Spec(Ros2Messages.STRING, Ros2Messages.STRING_TEXT,
                    Map.of("json_schema", schema.name()))), t,
                    Ros2Messages.encodeString(new String(json, StandardCharsets.UTF_8)));
        }
        return new Message(channel(post, new Spec(schema.name(), "jsonschema", schema(schema.text()), "json",
                Map.of())), t, json);
    }

    private Spec ros2Spec(String name, String text, Map<String, String> metadata) {
        return new Spec(name, Ros2Messages.SCHEMA_ENCODING, schema(text), Ros2Messages.MESSAGE_ENCODING,
                ros2Metadata(metadata));
    }

    private static Map<String, String> ros2Metadata(Map<String, String> metadata) {
        Map<String, String> m = new LinkedHashMap<>(metadata);
        m.putIfAbsent("offered_qos_profiles", "");
        return m;
    }

    /** rosbag2's YAML for a transient-local ("latched") publisher, as {@code /tf_static} has. */
    static final String LATCHED_QOS = String.join("\n",
            "- history: 3", "  depth: 0", "  reliability: 1", "  durability: 1",
            "  deadline:", "    sec: 2147483647", "    nsec: 4294967295",
            "  lifespan:", "    sec: 2147483647", "    nsec: 4294967295",
            "  liveliness: 1",
            "  liveliness_lease_duration:", "    sec: 2147483647", "    nsec: 4294967295",
            "  avoid_ros_namespace_conventions: false");

    private byte[] schema(String text) {
        return schemaCache.computeIfAbsent(text, s -> s.getBytes(StandardCharsets.UTF_8));
    }

    private byte[] protobufSchema(String name) {
        return schemaCache.computeIfAbsent("protobuf:" + name, k -> FoxgloveProtobuf.schemaData(name));
    }

    private Channel channel(Post<?> post, Spec spec) {
        return channel(post.key().name(), post.key().type(), post.source(), spec);
    }

    private Channel channel(String key, Class<?> type, String source, Spec spec) {
        String topic = ros2() ? rosTopic(key) : key;
        ChannelKey k = new ChannelKey(topic, type, source);
        Channel c = channels.get(k);
        if (c == null) {
            Map<String, String> meta = new LinkedHashMap<>(spec.metadata());
            meta.put("source", source);
            meta.put("java_type", type.getName());
            c = new Channel(channels.size() + 1, topic, spec.schemaName(), spec.schemaEncoding(), spec.schemaData(),
                    spec.messageEncoding(), meta);
            channels.put(k, c);
        }
        return c;
    }

    /** An absolute ROS 2 topic name for a key: {@code laser/scan} -> {@code /laser/scan}. */
    static String rosTopic(String key) {
        if (key.startsWith("/")) {
            return key;
        }
        StringBuilder sb = new StringBuilder("/");
        for (char ch : key.toCharArray()) {
            sb.append(Character.isLetterOrDigit(ch) && ch < 128 || ch == '_' || ch == '/' ? ch : '_');
        }
        return sb.toString();
    }
}
