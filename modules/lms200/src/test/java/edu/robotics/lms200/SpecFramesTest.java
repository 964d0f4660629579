package edu.robotics.lms200;

import static org.assertj.core.api.Assertions.assertThat;

import java.util.Arrays;
import org.junit.jupiter.api.Test;

/**
 * The fakes' hand-built telegrams ({@link SpecFrames}) against the spec's own example and, as a
 * cross-check that skips without {@code ../shared}, against the real device's telegrams in the vector
 * file: the fakes need no vector file, but must still say what the device says.
 */
class SpecFramesTest {

    @Test
    void theChecksumIsTheSpecsSelfTest() {
        // spec §4: lmsCrc16(02 00 01 00 31) = 0x1215
        assertThat(SpecFrames.crc(SpecFrames.hex("02 00 01 00 31"), 0, 5)).isEqualTo(0x1215);
        assertThat(SpecFrames.frame(0x00, new byte[] {0x31})).isEqualTo(SpecFrames.hex("02 00 01 00 31 15 12"));
    }

    @Test
    void aFrameWithABadChecksumHasNoPayload() {
        byte[] f = SpecFrames.reply(0xA0, (byte) 0);
        assertThat(SpecFrames.payloadOf(f)).isEqualTo(SpecFrames.hex("A0 00 10"));
        f[f.length - 1] ^= 1;
        assertThat(SpecFrames.payloadOf(f)).isNull();
    }

    @Test
    void everyVectorChecksumAgreesWithTheFakesChecksum() {
        for (Lms200Vectors.Vector v : Lms200Vectors.all()) {
            // every vector is one complete frame with a valid checksum
            assertThat(SpecFrames.payloadOf(v.bytes())).as(v.name()).isNotNull();
        }
    }

    @Test
    void theStatusBlockOfTheRealUnitIsTheVectorInEveryFieldTheDriverReads() {
        StatusBlock real = StatusBlock.decode(Telegram.parse(Lms200Vectors.bytes("real_lms_b1_status")));
        StatusBlock fake = StatusBlock.decode(Telegram.parse(SpecFrames.status(SpecFrames.Status.ofTheRealUnit())));
        assertThat(fake.firmwareVersion()).isEqualTo(real.firmwareVersion());
        assertThat(fake.operatingMode()).isEqualTo(real.operatingMode());
        assertThat(fake.defective()).isEqualTo(real.defective());
        assertThat(fake.serialNumber()).isEqualTo(real.serialNumber());
        assertThat(fake.motorMicrosPerNinetiethRotation()).isEqualTo(real.motorMicrosPerNinetiethRotation());
        assertThat(fake.measuringModeCode()).isEqualTo(real.measuringModeCode());
        assertThat(fake.angleDeg()).isEqualTo(real.angleDeg());
        assertThat(fake.resolutionCentiDeg()).isEqualTo(real.resolutionCentiDeg());
        assertThat(fake.baudCode()).isEqualTo(real.baudCode());
        assertThat(fake.permanentBaud()).isEqualTo(real.permanentBaud());
        assertThat(fake.deviceAddress()).isEqualTo(real.deviceAddress());
        assertThat(fake.unit()).isEqualTo(real.unit());
        assertThat(fake.laserOn()).isEqualTo(real.laserOn());
        assertThat(fake.bootVersion()).isEqualTo(real.bootVersion());
    }

    @Test
    void repliesAreTheVectorsByteForByte() {
        byte[] realConfig = Arrays.copyOfRange(Lms200Vectors.bytes("real_lms_f4_config"), 5, 5 + 34);
        assertThat(SpecFrames.reply(0xF4, realConfig)).isEqualTo(Lms200Vectors.bytes("real_lms_f4_config"));
        assertThat(SpecFrames.textReply(0x90, SpecFrames.TYPE)).isEqualTo(Lms200Vectors.bytes("lms_90_poweron_v0210"));
        assertThat(SpecFrames.textReply(0xBA, SpecFrames.TYPE)).isEqualTo(Lms200Vectors.bytes("lms_ba_type_v0210"));
        assertThat(SpecFrames.scan361At1000Mm()).isEqualTo(Lms200Vectors.bytes("synthetic_b0_361_mm_1000"));
    }
}
