package edu.robotics.lms200;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.data.RangeState;
import org.junit.jupiter.api.Test;

/**
 * BFh, mean values of a sub-range (TL Table 7-69), from byte vectors written out by hand from the
 * layout (checksums computed with the spec's routine, independently of the production encoder).
 */
class MeanSubrangeValuesTest {
    /** Means of 5 scans, values 10..12, mm: 1000, no echo (1FFFh), too far (1FF7h); no indices. */
    private static final String FIVE_SCANS_10_TO_12_MM = "02 80 0F 00 BF 05 0A 00 0C 00 03 40 E8 03 FF 1F F7 1F 10 4C 5F";
    /** Means of 250 scans, values 1..2, cm: 100, 200; scan index 2Ah, telegram index 07h. The same LEN 15. */
    private static final String TWO_HUNDRED_FIFTY_SCANS_1_TO_2_CM_INDICES =
            "02 80 0F 00 BF FA 01 00 02 00 02 00 64 00 C8 00 2A 07 10 1C 42";

    private static Lms200Reply decode(String hex, MeasuringMode mode) {
        return Lms200Replies.decode(Telegram.parse(SpecFrames.hex(hex)), mode);
    }

    @Test
    void decodesTheFieldsValuesAndCodes() {
        MeanSubrangeValues v = (MeanSubrangeValues) decode(FIVE_SCANS_10_TO_12_MM, MeasuringMode.MODE_00);
        assertThat(v.code()).isEqualTo(0xBF);
        assertThat(v.scansAveraged()).isEqualTo(5);
        assertThat(v.first()).isEqualTo(10);
        assertThat(v.last()).isEqualTo(12);
        assertThat(v.count()).isEqualTo(3);
        assertThat(v.unit()).isEqualTo(DistanceUnit.MILLIMETRE);
        assertThat(v.hasRealTimeIndices()).isFalse();
        assertThat(v.state(0)).isEqualTo(RangeState.VALID);
        assertThat(v.rangeMm(0)).isEqualTo(1000);
        assertThat(v.state(1)).isEqualTo(RangeState.NO_ECHO);
        assertThat(v.state(2)).isEqualTo(RangeState.TOO_FAR);
        assertThat(v.rangeMm(1)).isZero();
        assertThat(v.status()).isEqualTo(0x10);
    }

    @Test
    void theIndexBytesAreTakenFromLenNotFromTheConfiguration() {
        MeanSubrangeValues v = (MeanSubrangeValues) decode(TWO_HUNDRED_FIFTY_SCANS_1_TO_2_CM_INDICES,
                MeasuringMode.MODE_00);
        assertThat(v.scansAveraged()).isEqualTo(250);
        assertThat(v.count()).isEqualTo(2);
        assertThat(v.unit()).isEqualTo(DistanceUnit.CENTIMETRE);
        assertThat(v.rangeMm(0)).isEqualTo(1000);
        assertThat(v.rangeMm(1)).isEqualTo(2000);
        assertThat(v.hasRealTimeIndices()).isTrue();
        assertThat(v.scanIndex()).isEqualTo(0x2A);
        assertThat(v.telegramIndex()).isEqualTo(0x07);
    }

    @Test
    void theCodesFollowTheMeasuringModesMask() {
        // in a 14-bit mode 1FFFh is a distance (8191 mm), not "no echo"
        MeanSubrangeValues v = (MeanSubrangeValues) decode(FIVE_SCANS_10_TO_12_MM, MeasuringMode.MODE_04);
        assertThat(v.state(1)).isEqualTo(RangeState.VALID);
        assertThat(v.rangeMm(1)).isEqualTo(0x1FFF);
    }

    @Test
    void aCountWordThatDisagreesWithTheRangeIsAFormatError() {
        byte[] p = SpecFrames.hex("BF 05 0A 00 0C 00 04 40 E8 03 FF 1F F7 1F 10"); // count 4 for 10..12
        Telegram t = Telegram.parse(SpecFrames.frame(SpecFrames.DEVICE, p));
        assertThatThrownBy(() -> Lms200Replies.decode(t, MeasuringMode.MODE_00))
                .isInstanceOf(TelegramFormatException.class).hasMessageContaining("holds 3");
    }

    @Test
    void aLenThatFitsNeitherLayoutIsAFormatError() {
        byte[] p = SpecFrames.hex("BF 05 0A 00 0C 00 03 40 E8 03 FF 1F F7 1F 00 10"); // one byte too many
        Telegram t = Telegram.parse(SpecFrames.frame(SpecFrames.DEVICE, p));
        assertThatThrownBy(() -> Lms200Replies.decode(t, MeasuringMode.MODE_00))
                .isInstanceOf(TelegramFormatException.class).hasMessageContaining("needs LEN 15");
    }

    @Test
    void theRequestsAreWhatTheManualPrints() {
        Lms200Commands c = Lms200Commands.broadcast();
        // 3F n first last (TL Table 7-66); 20 28 n first last with n as a BYTE, as sicktoolbox sends it
        assertThat(SpecFrames.payloadOf(c.requestMeanSubrange(5, 10, 12))).isEqualTo(SpecFrames.hex("3F 05 0A 00 0C 00"));
        assertThat(SpecFrames.payloadOf(c.streamMeanSubrange(5, 10, 12))).isEqualTo(SpecFrames.hex("20 28 05 0A 00 0C 00"));
        assertThatThrownBy(() -> c.requestMeanSubrange(1, 10, 12)).hasMessageContaining("2..250");
        assertThatThrownBy(() -> c.requestMeanSubrange(5, 12, 10)).hasMessageContaining("1 <= first <= last");
    }
}
