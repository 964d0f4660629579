package edu.robotics.mcap.schema;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import com.google.protobuf.CodedOutputStream;
import com.google.protobuf.Descriptors.Descriptor;
import com.google.protobuf.DynamicMessage;
import java.io.ByteArrayOutputStream;
import java.util.Arrays;
import org.junit.jupiter.api.Test;

/** A scan's ranges and intensities read off the wire agree with protobuf's own DynamicMessage. */
class RepeatedDoublesTest {
    private static final Descriptor LASER_SCAN = ProtobufSchemas.descriptor(FoxgloveProtobuf.LASER_SCAN,
            FoxgloveProtobuf.schemaData(FoxgloveProtobuf.LASER_SCAN));

    private static LaserScanMessage scan(double[] ranges, double[] intensities) {
        double step = Math.toRadians(0.5);
        return new LaserScanMessage(1_700_000_000_123_456_789L, "laser", -Math.PI / 2, step, ranges, intensities, 0,
                Double.POSITIVE_INFINITY, 0, 0, null);
    }

    private static double[] dynamicMessageValues(byte[] data, String field) {
        DynamicMessage m = ProtobufSchemas.parse(LASER_SCAN, data);
        return ProtobufSchemas.numbers(m, field);
    }

    @Test
    void packedFieldsMatchDynamicMessageAndTheRestKeepsTheOtherFields() {
        double[] ranges = {1.5, Double.NaN, Double.POSITIVE_INFINITY, 0.02, 8.183};
        double[] intensities = {0, 1, 2, 3, 4};
        byte[] data = FoxgloveProtobuf.encodeLaserScan(scan(ranges, intensities));
        RepeatedDoubles split = RepeatedDoubles.split(LASER_SCAN, data, "ranges", "intensities");
        assertThat(split.values(0)).containsExactly(dynamicMessageValues(data, "ranges"));
        assertThat(split.values(1)).containsExactly(intensities);
        DynamicMessage rest = ProtobufSchemas.parse(LASER_SCAN, split.rest());
        assertThat(ProtobufSchemas.text(rest, "frame_id")).isEqualTo("laser");
        assertThat(ProtobufSchemas.numbers(rest, "ranges")).isEmpty();
        assertThat(ProtobufSchemas.time(rest, "timestamp")).isEqualTo(1_700_000_000_123_456_789L);
    }

    @Test
    void unpackedDoublesAsOlderWritersSendThemAreReadToo() throws Exception {
        ByteArrayOutputStream buf = new ByteArrayOutputStream();
        CodedOutputStream out = CodedOutputStream.newInstance(buf);
        out.writeString(2, "laser");
        for (double r : new double[] {1.0, 2.0, 3.0}) {
            out.writeDouble(6, r); // one tag per value
        }
        out.flush();
        byte[] data = buf.toByteArray();
        assertThat(dynamicMessageValues(data, "ranges")).containsExactly(1.0, 2.0, 3.0);
        assertThat(RepeatedDoubles.split(LASER_SCAN, data, "ranges").values(0)).containsExactly(1.0, 2.0, 3.0);
    }

    @Test
    void aLongScanDecodesWhole() {
        double[] ranges = new double[1081];
        Arrays.setAll(ranges, i -> i * 0.001);
        byte[] data = FoxgloveProtobuf.encodeLaserScan(scan(ranges, new double[0]));
        assertThat(FoxgloveProtobuf.decodeLaserScan(LASER_SCAN, data).rangesM()).containsExactly(ranges);
    }

    @Test
    void aFieldTheSchemaDoesNotHaveIsEmpty() {
        byte[] data = FoxgloveProtobuf.encodeLaserScan(scan(new double[] {1, 2}, new double[0]));
        assertThat(RepeatedDoubles.split(LASER_SCAN, data, "no_such_field").values(0)).isEmpty();
    }

    @Test
    void truncatedBytesAreADecodeError() {
        byte[] data = FoxgloveProtobuf.encodeLaserScan(scan(new double[] {1, 2, 3, 4}, new double[0]));
        byte[] cut = Arrays.copyOf(data, data.length - 5);
        assertThatThrownBy(() -> FoxgloveProtobuf.decodeLaserScan(LASER_SCAN, cut))
                .isInstanceOf(MessageDecodeException.class);
    }
}
