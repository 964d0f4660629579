package edu.robotics.lms200;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class Lms200RepliesTest {

    private static Lms200Reply decode(String vector) {
        return Lms200Replies.decode(Telegram.parse(Lms200Vectors.bytes(vector)), MeasuringMode.MODE_00);
    }

    @Test
    void decodesEveryDeviceVectorWithoutError() {
        for (Lms200Vectors.Vector v : Lms200Vectors.all()) {
            if (!v.name().startsWith("host_")) {
                Lms200Reply r = Lms200Replies.decode(Telegram.parse(v.bytes()), MeasuringMode.MODE_04);
                assertThat(r.code()).as(v.name()).isEqualTo(v.bytes()[4] & 0xFF);
                assertThat(r.status()).as(v.name()).isEqualTo(v.bytes()[v.bytes().length - 3] & 0xFF);
            }
        }
    }

    @Test
    void modeSwitchSuccessAndRefusal() {
        assertThat(((Lms200Replies.ModeSwitch) decode("lms_a0_00_mode_switch_ok")).ok()).isTrue();
        Lms200Replies.ModeSwitch refused = (Lms200Replies.ModeSwitch) decode("lms_a0_01_wrong_password_or_fault");
        assertThat(refused.ok()).isFalse();
        assertThat(refused.result()).isEqualTo(1);
        assertThat(((Lms200Replies.ModeSwitch) decode("lms_a0_00_from_address_1")).ok()).isTrue();
    }

    @Test
    void variantAccepted() {
        Lms200Replies.Variant v = (Lms200Replies.Variant) decode("lms_bb_01_variant_180_050_ok");
        assertThat(v.accepted()).isTrue();
        assertThat(v.variant()).contains(ScanVariant.DEG180_STEP0_50);
    }

    @Test
    void typeStringAndPowerOnMessage() {
        assertThat(((Lms200Replies.TypeString) decode("real_lms_ba_type_v0219")).type())
                .isEqualTo("LMS200;S18063;V02.19 ");
        assertThat(((Lms200Replies.PowerOn) decode("lms_90_poweron_v0210")).type())
                .isEqualTo("LMS200;301063;V02.10 ");
    }

    @Test
    void resetAndRejection() {
        assertThat(decode("lms_91_reset_acknowledged")).isInstanceOf(Lms200Replies.ResetAcknowledged.class);
        assertThat(decode("lms_92_command_not_allowed")).isInstanceOf(Lms200Replies.CommandRejected.class);
    }

    @Test
    void emptyAndRealErrorLists() {
        assertThat(((Lms200Replies.ErrorList) decode("lms_b2_no_errors")).errors()).isEmpty();
        Lms200Replies.ErrorList real = (Lms200Replies.ErrorList) decode("real_lms_b2_error_list");
        assertThat(real.errors()).hasSize(11);
        assertThat(real.errors().get(0)).isEqualTo(new Lms200Replies.DeviceError(0x84, 22));
        assertThat(real.errors().get(0).current()).isFalse();
        assertThat(real.errors().get(10).current()).isTrue();
        assertThat(real.errors().get(10).number()).isEqualTo(49);
        assertThat(real.deviceStatus().severity()).isEqualTo(DeviceStatus.Severity.INFO);
    }

    @Test
    void configurationOfTheRealDevice() {
        ConfigurationBlock c = ((Lms200Replies.Configuration) decode("real_lms_f4_config")).block();
        assertThat(c.size()).isEqualTo(34);
        assertThat(c.measuringModeCode()).isEqualTo(4);
        assertThat(c.unit()).isEqualTo(DistanceUnit.MILLIMETRE);
        assertThat(c.realTimeIndices()).isFalse();
        assertThat(c.bytes()[2]).isEqualTo((byte) 0x70);
    }

    @Test
    void configurationWriteAccepted() {
        Lms200Replies.ConfigurationWritten w = (Lms200Replies.ConfigurationWritten) decode("real_lms_f7_config_accepted");
        assertThat(w.accepted()).isTrue();
        assertThat(w.block()).isEqualTo(((Lms200Replies.Configuration) decode("real_lms_f4_config")).block());
    }

    @Test
    void statusBlockFieldsAtTheDocumentedOffsets() {
        StatusBlock s = (StatusBlock) decode("real_lms_b1_status");
        assertThat(s.firmwareVersion()).isEqualTo("V02.19");
        assertThat(s.operatingMode()).isEqualTo(0x25);
        assertThat(s.defective()).isFalse();
        assertThat(s.serialNumber()).isEqualTo("05270497");
        assertThat(s.motorMicrosPerNinetiethRotation()).isEqualTo(148);
        assertThat(s.measuringMode()).contains(MeasuringMode.MODE_04);
        assertThat(s.variant()).contains(ScanVariant.DEG180_STEP0_50);
        assertThat(s.baudCode()).isEqualTo(0x8019);
        assertThat(s.baudRate()).contains(BaudRate.B38400);
        assertThat(s.permanentBaud()).isFalse();
        assertThat(s.deviceAddress()).isZero();
        assertThat(s.unit()).isEqualTo(DistanceUnit.MILLIMETRE);
        assertThat(s.laserOn()).isTrue();
        assertThat(s.bootVersion()).isEqualTo("V02.02");
    }

    @Test
    void repliesWithoutADecoderAreKeptVerbatim() {
        Lms200Reply r = decode("lms_c1_corrected_len");
        assertThat(r).isInstanceOf(Lms200Replies.Other.class);
        assertThat(((Lms200Replies.Other) r).telegram().u8(1)).isEqualTo(1);
    }

    @Test
    void rejectsAStatusBlockOfTheWrongLength() {
        Telegram shortB1 = Telegram.of(0x80, new byte[] {(byte) 0xB1, 0x10});
        assertThatThrownBy(() -> Lms200Replies.decode(shortB1, MeasuringMode.MODE_00))
                .isInstanceOf(TelegramFormatException.class).hasMessageContaining("at least 154");
    }

    @Test
    void statusByteSeverityAndFlags() {
        assertThat(new DeviceStatus(0x10).needsAttention()).isFalse();
        assertThat(new DeviceStatus(0x11).needsAttention()).isFalse();
        assertThat(new DeviceStatus(0x12).needsAttention()).isTrue();
        assertThat(new DeviceStatus(0x90).polluted()).isTrue();
        assertThat(new DeviceStatus(0x50).implausibleValues()).isTrue();
    }
}
