package edu.robotics.mcap.schema;

import com.google.protobuf.CodedInputStream;
import com.google.protobuf.CodedOutputStream;
import com.google.protobuf.Descriptors.Descriptor;
import com.google.protobuf.Descriptors.FieldDescriptor;
import com.google.protobuf.InvalidProtocolBufferException;
import com.google.protobuf.WireFormat;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.util.Arrays;

/**
 * A message's large repeated {@code double} fields (a scan's ranges and intensities), read straight
 * off the wire with protobuf's {@link CodedInputStream}, and the rest of the message for
 * {@code DynamicMessage}. Parsing the whole scan as a {@code DynamicMessage} adds every one of its
 * 722 doubles through reflection, boxed: the replay profile showed that as a third of the replay
 * path. Fields are still found by name in the file's own schema, so any writer's field numbers
 * work; packed and unpacked encodings are both read.
 */
final class RepeatedDoubles {
    private final double[][] values;
    private final byte[] rest;

    private RepeatedDoubles(double[][] values, byte[] rest) {
        this.values = values;
        this.rest = rest;
    }

    /**
     * Splits {@code data} into the named repeated double fields (absent or not of that type: left in
     * the rest, read as empty) and the other fields' bytes.
     *
     * @throws MessageDecodeException if the bytes are no valid protobuf message
     */
    static RepeatedDoubles split(Descriptor type, byte[] data, String... names) {
        int[] numbers = new int[names.length];
        for (int i = 0; i < names.length; i++) {
            FieldDescriptor f = type.findFieldByName(names[i]);
            boolean doubles = f != null && f.isRepeated() && f.getType() == FieldDescriptor.Type.DOUBLE;
            numbers[i] = doubles ? f.getNumber() : -1;
        }
        double[][] values = new double[names.length][];
        int[] counts = new int[names.length];
        for (int i = 0; i < names.length; i++) {
            values[i] = new double[0];
        }
        ByteArrayOutputStream restBytes = new ByteArrayOutputStream();
        try {
            CodedInputStream in = CodedInputStream.newInstance(data);
            CodedOutputStream rest = CodedOutputStream.newInstance(restBytes);
            int tag;
            while ((tag = in.readTag()) != 0) {
                int k = indexOf(numbers, WireFormat.getTagFieldNumber(tag));
                int wire = WireFormat.getTagWireType(tag);
                if (k >= 0 && wire == WireFormat.WIRETYPE_LENGTH_DELIMITED) {
                    int length = in.readRawVarint32();
                    if (length < 0 || length % 8 != 0) {
                        throw new MessageDecodeException(type.getFullName() + "." + names[k]
                                + ": packed doubles of " + length + " bytes");
                    }
                    values[k] = ensure(values[k], counts[k] + length / 8);
                    for (int n = length / 8; n > 0; n--) {
                        values[k][counts[k]++] = in.readDouble();
                    }
                } else if (k >= 0 && wire == WireFormat.WIRETYPE_FIXED64) {
                    values[k] = ensure(values[k], counts[k] + 1);
                    values[k][counts[k]++] = in.readDouble();
                } else if (!in.skipField(tag, rest)) {
                    break; // an end-group tag: not expected at the top level; let DynamicMessage judge
                }
            }
            rest.flush();
        } catch (InvalidProtocolBufferException e) {
            throw new MessageDecodeException(type.getFullName() + ": not a valid protobuf message: " + e.getMessage(), e);
        } catch (IOException e) {
            throw new MessageDecodeException(type.getFullName() + ": " + e.getMessage(), e);
        }
        for (int i = 0; i < names.length; i++) {
            if (values[i].length != counts[i]) {
                values[i] = Arrays.copyOf(values[i], counts[i]);
            }
        }
        return new RepeatedDoubles(values, restBytes.toByteArray());
    }

    private static int indexOf(int[] numbers, int number) {
        for (int i = 0; i < numbers.length; i++) {
            if (numbers[i] == number) {
                return i;
            }
        }
        return -1;
    }

    private static double[] ensure(double[] a, int size) {
        return a.length >= size ? a : Arrays.copyOf(a, Math.max(size, a.length * 2));
    }

    /** The values of the {@code i}-th named field, in wire order. */
    double[] values(int i) {
        return values[i];
    }

    /** The message without the named fields. */
    byte[] rest() {
        return rest;
    }
}
