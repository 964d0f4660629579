package edu.robotics.mcap.schema;

import com.google.protobuf.CodedOutputStream;
import com.google.protobuf.DescriptorProtos.DescriptorProto;
import com.google.protobuf.DescriptorProtos.FieldDescriptorProto;
import com.google.protobuf.DescriptorProtos.FileDescriptorProto;
import com.google.protobuf.DescriptorProtos.FileDescriptorSet;
import com.google.protobuf.Descriptors.Descriptor;
import com.google.protobuf.DynamicMessage;
import com.google.protobuf.Timestamp;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.util.ArrayList;
import java.util.List;

/**
 * Foxglove's message schemas in their protobuf encoding, the Foxglove SDK's default (schema encoding
 * and message encoding {@code protobuf}; the Schema record holds a {@code FileDescriptorSet}):
 * {@code foxglove.LaserScan}, {@code foxglove.FrameTransform}, {@code foxglove.FrameTransforms},
 * {@code foxglove.PoseInFrame} and {@code foxglove.PosesInFrame}.
 *
 * <p>Writing: the descriptors are built here from the field layout of Foxglove's {@code .proto} files
 * (names, numbers and types; {@code FoxgloveProtobufTest} compares them with those the Foxglove SDK
 * writes) and messages are serialised with {@link CodedOutputStream}. Non-finite ranges are written as
 * they are (protobuf doubles carry NaN and Inf), so readings without a distance follow REP 117 and are
 * not drawn by the 3D panel (docs/recordings.md).
 *
 * <p>Reading accepts any writer's descriptors ({@link ProtobufSchemas}): fields are taken by name.
 */
public final class FoxgloveProtobuf {

    public static final String LASER_SCAN = "foxglove.LaserScan";
    public static final String FRAME_TRANSFORM = "foxglove.FrameTransform";
    public static final String FRAME_TRANSFORMS = "foxglove.FrameTransforms";
    public static final String POSE_IN_FRAME = "foxglove.PoseInFrame";
    public static final String POSES_IN_FRAME = "foxglove.PosesInFrame";

    private static final FileDescriptorProto TIMESTAMP_FILE = Timestamp.getDescriptor().getFile().toProto();
    private static final String TIMESTAMP_TYPE = ".google.protobuf.Timestamp";
    private static final FileDescriptorProto VECTOR3 = file("Vector3", List.of(),
            message("Vector3", dbl("x", 1), dbl("y", 2), dbl("z", 3)));
    private static final FileDescriptorProto QUATERNION = file("Quaternion", List.of(),
            message("Quaternion", dbl("x", 1), dbl("y", 2), dbl("z", 3), dbl("w", 4)));
    private static final FileDescriptorProto POSE = file("Pose", List.of(QUATERNION, VECTOR3),
            message("Pose", msg("position", 1, ".foxglove.Vector3"), msg("orientation", 2, ".foxglove.Quaternion")));
    private static final FileDescriptorProto LASER_SCAN_FILE = file("LaserScan", List.of(POSE, TIMESTAMP_FILE),
            message("LaserScan", msg("timestamp", 1, TIMESTAMP_TYPE), str("frame_id", 2),
                    msg("pose", 3, ".foxglove.Pose"), dbl("start_angle", 4), dbl("end_angle", 5),
                    repeated(dbl("ranges", 6)), repeated(dbl("intensities", 7))));
    private static final FileDescriptorProto FRAME_TRANSFORM_FILE = file("FrameTransform",
            List.of(QUATERNION, VECTOR3, TIMESTAMP_FILE),
            message("FrameTransform", msg("timestamp", 1, TIMESTAMP_TYPE), str("parent_frame_id", 2),
                    str("child_frame_id", 3), msg("translation", 4, ".foxglove.Vector3"),
                    msg("rotation", 5, ".foxglove.Quaternion")));
    private static final FileDescriptorProto FRAME_TRANSFORMS_FILE = file("FrameTransforms",
            List.of(FRAME_TRANSFORM_FILE),
            message("FrameTransforms", repeated(msg("transforms", 1, ".foxglove.FrameTransform"))));
    private static final FileDescriptorProto POSE_IN_FRAME_FILE = file("PoseInFrame", List.of(POSE, TIMESTAMP_FILE),
            message("PoseInFrame", msg("timestamp", 1, TIMESTAMP_TYPE), str("frame_id", 2),
                    msg("pose", 3, ".foxglove.Pose")));
    private static final FileDescriptorProto POSES_IN_FRAME_FILE = file("PosesInFrame",
            List.of(POSE, TIMESTAMP_FILE),
            message("PosesInFrame", msg("timestamp", 1, TIMESTAMP_TYPE), str("frame_id", 2),
                    repeated(msg("poses", 3, ".foxglove.Pose"))));

    private FoxgloveProtobuf() {
    }

    private static FileDescriptorProto file(String name, List<FileDescriptorProto> deps, DescriptorProto message) {
        FileDescriptorProto.Builder b = FileDescriptorProto.newBuilder().setName("foxglove/" + name + ".proto")
                .setPackage("foxglove").setSyntax("proto3").addMessageType(message);
        deps.forEach(d -> b.addDependency(d.getName()));
        return b.build();
    }

    private static DescriptorProto message(String name, FieldDescriptorProto... fields) {
        return DescriptorProto.newBuilder().setName(name).addAllField(List.of(fields)).build();
    }

    private static FieldDescriptorProto field(String name, int number, FieldDescriptorProto.Type type) {
        return FieldDescriptorProto.newBuilder().setName(name).setNumber(number).setType(type)
                .setLabel(FieldDescriptorProto.Label.LABEL_OPTIONAL).setJsonName(jsonName(name)).build();
    }

    private static FieldDescriptorProto dbl(String name, int number) {
        return field(name, number, FieldDescriptorProto.Type.TYPE_DOUBLE);
    }

    private static FieldDescriptorProto str(String name, int number) {
        return field(name, number, FieldDescriptorProto.Type.TYPE_STRING);
    }

    private static FieldDescriptorProto msg(String name, int number, String type) {
        return field(name, number, FieldDescriptorProto.Type.TYPE_MESSAGE).toBuilder().setTypeName(type).build();
    }

    private static FieldDescriptorProto repeated(FieldDescriptorProto f) {
        return f.toBuilder().setLabel(FieldDescriptorProto.Label.LABEL_REPEATED).build();
    }

    /** protoc's json_name: lower camel case of the field name. */
    private static String jsonName(String name) {
        StringBuilder sb = new StringBuilder();
        boolean upper = false;
        for (char c : name.toCharArray()) {
            if (c == '_') {
                upper = true;
            } else {
                sb.append(upper ? Character.toUpperCase(c) : c);
                upper = false;
            }
        }
        return sb.toString();
    }

    /** The serialized {@code FileDescriptorSet} of a schema, dependencies first (as protoc orders them). */
    public static byte[] schemaData(String schemaName) {
        FileDescriptorProto root = switch (schemaName) {
            case LASER_SCAN -> LASER_SCAN_FILE;
            case FRAME_TRANSFORM -> FRAME_TRANSFORM_FILE;
            case FRAME_TRANSFORMS -> FRAME_TRANSFORMS_FILE;
            case POSE_IN_FRAME -> POSE_IN_FRAME_FILE;
            case POSES_IN_FRAME -> POSES_IN_FRAME_FILE;
            default -> throw new IllegalArgumentException("no protobuf schema here for " + schemaName);
        };
        List<FileDescriptorProto> files = new ArrayList<>();
        addWithDependencies(root, files);
        return FileDescriptorSet.newBuilder().addAllFile(files).build().toByteArray();
    }

    private static void addWithDependencies(FileDescriptorProto f, List<FileDescriptorProto> out) {
        for (FileDescriptorProto d : List.of(VECTOR3, QUATERNION, POSE, TIMESTAMP_FILE, FRAME_TRANSFORM_FILE)) {
            if (f.getDependencyList().contains(d.getName())) {
                addWithDependencies(d, out);
            }
        }
        if (out.stream().noneMatch(o -> o.getName().equals(f.getName()))) {
            out.add(f);
        }
    }

    // ---- writing ----

    /** A length-delimited sub-message written by {@code body}. */
    private interface Body {
        void write(CodedOutputStream out) throws IOException;
    }

    private static byte[] bytes(Body body) {
        try {
            java.io.ByteArrayOutputStream buf = new java.io.ByteArrayOutputStream(128);
            CodedOutputStream out = CodedOutputStream.newInstance(buf);
            body.write(out);
            out.flush();
            return buf.toByteArray();
        } catch (IOException e) {
            throw new UncheckedIOException("writing protobuf to memory failed", e);
        }
    }

    private static void timestamp(CodedOutputStream out, int field, long nanos) throws IOException {
        if (nanos < 0) {
            throw new IllegalArgumentException("timestamps are >= 0 here, got " + nanos + " ns");
        }
        long sec = nanos / 1_000_000_000L;
        int ns = (int) (nanos % 1_000_000_000L);
        out.writeByteArray(field, bytes(o -> {
            if (sec != 0) {
                o.writeInt64(1, sec);
            }
            if (ns != 0) {
                o.writeInt32(2, ns);
            }
        }));
    }

    private static void doubles(CodedOutputStream out, int field, double... values) throws IOException {
        for (int i = 0; i < values.length; i++) {
            if (Double.doubleToRawLongBits(values[i]) != 0) { // proto3: zero is the default, left out
                out.writeDouble(field + i, values[i]);
            }
        }
    }

    private static void packed(CodedOutputStream out, int field, double[] values) throws IOException {
        if (values.length == 0) {
            return;
        }
        out.writeTag(field, com.google.protobuf.WireFormat.WIRETYPE_LENGTH_DELIMITED);
        out.writeUInt32NoTag(8 * values.length);
        for (double v : values) {
            out.writeDoubleNoTag(v);
        }
    }

    /** A {@code foxglove.LaserScan} with identity pose; ranges as given (NaN and Inf are kept). */
    public static byte[] encodeLaserScan(LaserScanMessage scan) {
        return bytes(out -> {
            timestamp(out, 1, scan.timestampNanos());
            if (!scan.frameId().isEmpty()) {
                out.writeString(2, scan.frameId());
            }
            out.writeByteArray(3, bytes(p -> p.writeByteArray(2, bytes(q -> q.writeDouble(4, 1.0))))); // identity
            doubles(out, 4, scan.startAngleRad(), scan.endAngleRad());
            packed(out, 6, scan.rangesM());
            packed(out, 7, scan.intensities());
        });
    }

    private static byte[] transformBody(FoxgloveFrameTransform t) {
        return bytes(out -> {
            timestamp(out, 1, t.timestampNanos());
            out.writeString(2, t.parentFrameId());
            out.writeString(3, t.childFrameId());
            out.writeByteArray(4, bytes(v -> doubles(v, 1, t.xM(), t.yM(), t.zM())));
            out.writeByteArray(5, bytes(q -> doubles(q, 1, t.qx(), t.qy(), t.qz(), t.qw())));
        });
    }

    /** A {@code foxglove.FrameTransform}. */
    public static byte[] encodeFrameTransform(FoxgloveFrameTransform t) {
        return transformBody(t);
    }

    /** A {@code foxglove.FrameTransforms} holding these transforms. */
    public static byte[] encodeFrameTransforms(List<FoxgloveFrameTransform> transforms) {
        return bytes(out -> {
            for (FoxgloveFrameTransform t : transforms) {
                out.writeByteArray(1, transformBody(t));
            }
        });
    }

    /** A {@code foxglove.PoseInFrame}: the child frame's pose in the parent frame of {@code t}. */
    public static byte[] encodePoseInFrame(FoxgloveFrameTransform t) {
        return bytes(out -> {
            timestamp(out, 1, t.timestampNanos());
            out.writeString(2, t.parentFrameId());
            out.writeByteArray(3, bytes(p -> {
                p.writeByteArray(1, bytes(v -> doubles(v, 1, t.xM(), t.yM(), t.zM())));
                p.writeByteArray(2, bytes(q -> doubles(q, 1, t.qx(), t.qy(), t.qz(), t.qw())));
            }));
        });
    }

    // ---- reading ----

    /**
     * A {@code foxglove.LaserScan} of any writer.
     *
     * @param type the message's descriptor ({@link ProtobufSchemas#descriptor})
     * @throws MessageDecodeException if it does not parse or its pose is not the identity
     */
    public static LaserScanMessage decodeLaserScan(Descriptor type, byte[] data) {
        RepeatedDoubles arrays = RepeatedDoubles.split(type, data, "ranges", "intensities");
        DynamicMessage m = ProtobufSchemas.parse(type, arrays.rest());
        DynamicMessage pose = ProtobufSchemas.message(m, "pose");
        if (pose != null) {
            double[] p = pose(pose);
            if (!FoxgloveLaserScan.isIdentity(p[0], p[1], p[2], p[3], p[4], p[5], p[6])) {
                throw new MessageDecodeException(LASER_SCAN + ": only an identity pose is supported; the laser"
                        + " mounting belongs in a FrameTransform");
            }
        }
        double start = ProtobufSchemas.number(m, "start_angle", 0);
        double end = ProtobufSchemas.number(m, "end_angle", 0);
        double[] ranges = arrays.values(0);
        double step = ranges.length >= 2 ? (end - start) / (ranges.length - 1) : 0;
        return new LaserScanMessage(ProtobufSchemas.time(m, "timestamp"), ProtobufSchemas.text(m, "frame_id"), start,
                step, ranges, arrays.values(1), 0, Double.POSITIVE_INFINITY, 0, 0, null);
    }

    /** position x, y, z and orientation x, y, z, w of a {@code foxglove.Pose} (absent: identity). */
    private static double[] pose(DynamicMessage pose) {
        DynamicMessage p = ProtobufSchemas.message(pose, "position");
        DynamicMessage q = ProtobufSchemas.message(pose, "orientation");
        return new double[] {
            p == null ? 0 : ProtobufSchemas.number(p, "x", 0), p == null ? 0 : ProtobufSchemas.number(p, "y", 0),
            p == null ? 0 : ProtobufSchemas.number(p, "z", 0), q == null ? 0 : ProtobufSchemas.number(q, "x", 0),
            q == null ? 0 : ProtobufSchemas.number(q, "y", 0), q == null ? 0 : ProtobufSchemas.number(q, "z", 0),
            q == null ? 1 : ProtobufSchemas.number(q, "w", 1)};
    }

    private static FoxgloveFrameTransform transform(DynamicMessage t) {
        DynamicMessage tr = ProtobufSchemas.message(t, "translation");
        DynamicMessage q = ProtobufSchemas.message(t, "rotation");
        return new FoxgloveFrameTransform(Math.max(0, ProtobufSchemas.time(t, "timestamp")),
                ProtobufSchemas.text(t, "parent_frame_id"), ProtobufSchemas.text(t, "child_frame_id"),
                tr == null ? 0 : ProtobufSchemas.number(tr, "x", 0), tr == null ? 0 : ProtobufSchemas.number(tr, "y", 0),
                tr == null ? 0 : ProtobufSchemas.number(tr, "z", 0), q == null ? 0 : ProtobufSchemas.number(q, "x", 0),
                q == null ? 0 : ProtobufSchemas.number(q, "y", 0), q == null ? 0 : ProtobufSchemas.number(q, "z", 0),
                q == null ? 1 : ProtobufSchemas.number(q, "w", 1));
    }

    /**
     * The transforms of a {@code foxglove.FrameTransform} (one) or {@code foxglove.FrameTransforms}
     * (several) message; poses of {@code foxglove.PoseInFrame} / {@code PosesInFrame} as transforms
     * from their frame to {@code poseChildFrame}.
     *
     * @throws MessageDecodeException if it does not parse or the schema is none of these
     */
    public static List<FoxgloveFrameTransform> decodeTransforms(Descriptor type, byte[] data, String poseChildFrame) {
        DynamicMessage m = ProtobufSchemas.parse(type, data);
        List<FoxgloveFrameTransform> out = new ArrayList<>();
        switch (type.getFullName()) {
            case FRAME_TRANSFORM -> out.add(transform(m));
            case FRAME_TRANSFORMS -> ProtobufSchemas.messages(m, "transforms").forEach(t -> out.add(transform(t)));
            case POSE_IN_FRAME, POSES_IN_FRAME -> {
                long t = Math.max(0, ProtobufSchemas.time(m, "timestamp"));
                String frame = ProtobufSchemas.text(m, "frame_id");
                List<DynamicMessage> poses = type.getFullName().equals(POSE_IN_FRAME)
                        ? java.util.Collections.singletonList(ProtobufSchemas.message(m, "pose"))
                        : ProtobufSchemas.messages(m, "poses");
                for (DynamicMessage pose : poses) {
                    double[] p = pose == null ? new double[] {0, 0, 0, 0, 0, 0, 1} : pose(pose);
                    out.add(new FoxgloveFrameTransform(t, frame, poseChildFrame, p[0], p[1], p[2], p[3], p[4], p[5],
                            p[6]));
                }
            }
            default -> throw new MessageDecodeException("schema " + type.getFullName()
                    + " is not a transform or pose (expected " + FRAME_TRANSFORM + ", " + FRAME_TRANSFORMS + ", "
                    + POSE_IN_FRAME + " or " + POSES_IN_FRAME + ")");
        }
        return out;
    }
}
