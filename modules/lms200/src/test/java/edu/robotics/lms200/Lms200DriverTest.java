package edu.robotics.lms200;

import static edu.robotics.lms200.DriverBench.ms;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.RangeState;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/** The driver against a scripted device on a manual clock: every path of the connect sequence and after. */
class Lms200DriverTest {
    private static final long MS = 1_000_000L;
    private static final List<String> PLAIN_START = List.of("20 25", "31", "3A", "74", "3B B4 00 32 00", "20 24");

    private static DriverBench bench(Lms200Settings settings) {
        return new DriverBench(settings);
    }

    private static DriverBench started(Lms200Settings settings) {
        DriverBench b = bench(settings);
        b.start();
        return b;
    }

    private static boolean streamingWithin(DriverBench b, long millis) {
        return b.runUntil(b::streaming, ms(millis));
    }

    // ----------------------------------------------------------------- detection and baud switch

    @Test
    void findsADeviceAt9600AndSwitchesItToTheConfiguredRate() {
        DriverBench b = started(Lms200Settings.defaults()); // 38400 configured; device powered on at 9600
        assertThat(streamingWithin(b, 10_000)).isTrue();
        assertThat(b.deviceCommands()).containsExactly("20 25", "20 40", "31", "3A", "74", "3B B4 00 32 00", "20 24");
        assertThat(b.device.baud).isEqualTo(38400);
        assertThat(b.hostBaud).isEqualTo(38400);
        assertThat(b.driver.health().baud()).isEqualTo(38400);
        assertThat(b.driver.health().deviceType()).isEqualTo("LMS200;301063;V02.10");
    }

    @Test
    void probesTheConfiguredRateFirstThen9600() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        // 38400 first (configured): three unanswered probes; then 9600 answers
        List<String> probes = b.states.stream().filter(s -> s.contains("probing")).distinct().toList();
        assertThat(probes).containsExactly("DETECTING: probing at 38400 Bd", "DETECTING: probing at 9600 Bd");
        assertThat(b.written.subList(0, 4)).containsOnly("20 25");
    }

    @Test
    void answersTheBaudSwitchAtTheOldRateThenVerifiesAtTheNewOne() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        int switchIndex = b.written.indexOf("20 40");
        int verifyIndex = b.written.indexOf("31");
        long settled = b.writeTimes.get(verifyIndex) - b.writeTimes.get(switchIndex);
        assertThat(settled).isGreaterThanOrEqualTo(300 * MS); // 250-500 ms settle after the switch
        assertThat(b.baudChanges).endsWith(38400);
    }

    @Test
    void aDeviceAlreadyAtTheConfiguredRateIsNotSwitched() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 38400;
        b.hostBaud = 9600;
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.deviceCommands()).isEqualTo(PLAIN_START);
    }

    @Test
    void theProbeStopsAStreamLeftRunningBySomeoneElse() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 38400;
        b.device.streaming = true;
        b.device.send(b.device.scanFrame(), true); // a scan on the wire while the driver starts
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.deviceCommands().get(0)).isEqualTo("20 25");
        assertThat(b.values).allSatisfy(v -> assertThat(v.count()).isEqualTo(361));
    }

    @Test
    void findsADeviceAt19200AfterTheOtherRates() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 19200;
        b.start();
        assertThat(streamingWithin(b, 20_000)).isTrue();
        List<String> probes = b.states.stream().filter(s -> s.contains("probing")).distinct().toList();
        assertThat(probes).containsExactly("DETECTING: probing at 38400 Bd", "DETECTING: probing at 9600 Bd",
                "DETECTING: probing at 19200 Bd");
        assertThat(b.device.baud).isEqualTo(38400);
    }

    @Test
    void anAdapterThatCannotDo500kBdKeepsTheDetectedRate() {
        DriverBench b = bench(Lms200Settings.defaults().withBaud(BaudRate.B500000));
        b.refusedBauds.add(500000);
        b.start();
        assertThat(streamingWithin(b, 20_000)).isTrue();
        assertThat(b.device.baud).isEqualTo(9600);
        assertThat(b.deviceCommands()).doesNotContain("20 48");
        assertThat(b.warnings).anyMatch(w -> w.contains("refused 500000 Bd"));
    }

    // ----------------------------------------------------------------- configuration and variant

    @Test
    void setsTheOneDegreeVariant() {
        DriverBench b = started(Lms200Settings.defaults().withVariant(ScanVariant.DEG180_STEP1_00));
        assertThat(b.runUntil(() -> b.scans.size() >= 2, ms(10_000))).isTrue();
        assertThat(b.deviceCommands()).contains("3B B4 00 64 00");
        LaserRangeScanData s = b.scans.get(1);
        assertThat(s.count()).isEqualTo(181);
        assertThat(Math.toDegrees(s.angleStepRad())).isCloseTo(1.0, within(1e-9));
    }

    @Test
    void setsTheHundredDegreeQuarterStepVariant() {
        DriverBench b = started(Lms200Settings.defaults().withVariant(ScanVariant.DEG100_STEP0_25));
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.deviceCommands()).contains("3B 64 00 19 00");
        LaserRangeScanData s = b.scans.get(0);
        assertThat(s.count()).isEqualTo(401);
        assertThat(Math.toDegrees(s.startAngleRad())).isCloseTo(-50, within(1e-9));
    }

    @Test
    void aRefusedVariantIsReportedAndTheDevicesOwnIsStreamed() {
        DriverBench b = bench(Lms200Settings.defaults().withVariant(ScanVariant.DEG180_STEP1_00));
        b.device.refuseVariant = true;
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.warnings).anyMatch(w -> w.contains("refused variant"));
        assertThat(b.scans.get(0).count()).isEqualTo(361);
    }

    @Test
    void writesMillimetresOnlyWhenTheDeviceUsesCentimetres() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.config[6] = 0; // cm
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        List<String> cmds = b.deviceCommands();
        assertThat(cmds).contains("20 00 53 49 43 4B 5F 4C 4D 53");
        int write = cmds.indexOf(cmds.stream().filter(c -> c.startsWith("77")).findFirst().orElseThrow());
        assertThat(cmds.get(write)).startsWith("77 00 00 70 00 00 00 01"); // only the unit byte changed
        assertThat(cmds.get(write + 1)).isEqualTo("20 25"); // leave installation mode before 3Bh
        assertThat(b.device.config[6]).isEqualTo((byte) 1);
        assertThat(b.values.get(0).unit()).isEqualTo(DistanceUnit.MILLIMETRE);
    }

    @Test
    void neverWritesTheConfigurationWhenNothingChanges() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        assertThat(b.deviceCommands()).noneMatch(c -> c.startsWith("77") || c.startsWith("20 00"));
    }

    @Test
    void writesARequestedMeasuringModeAndDecodesWithIt() {
        DriverBench b = bench(Lms200Settings.defaults().withMeasuringMode(Optional.of(MeasuringMode.MODE_04)));
        b.device.scanWords = n -> {
            int[] w = new int[361];
            java.util.Arrays.fill(w, 0x205F); // 8287 mm with 14 bits; 95 mm + field A with 13
            return w;
        };
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.device.config[5]).isEqualTo((byte) 4);
        assertThat(b.driver.measuringMode()).isEqualTo(MeasuringMode.MODE_04);
        assertThat(b.scans.get(0).rangeMm(0)).isEqualTo(8287);
    }

    @Test
    void aWrongPasswordKeepsTheDeviceConfigurationAndStillStreams() {
        DriverBench b = bench(Lms200Settings.defaults().withPassword("WRONG_PW"));
        b.device.config[6] = 0;
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.warnings).anyMatch(w -> w.contains("installation mode refused"));
        assertThat(b.values.get(0).unit()).isEqualTo(DistanceUnit.CENTIMETRE);
        assertThat(b.scans.get(0).rangeMm(0)).isEqualTo(10_000); // 1000 cm
    }

    // ----------------------------------------------------------------- streaming

    @Test
    void streamsScansAtThePeriodOfTheWireModel() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        int before = b.scans.size();
        b.run(Duration.ofSeconds(5));
        // 732 bytes at 38400 Bd take 190.6 ms: every 8th 26.64 ms scan, 213.12 ms apart (spec §19.4)
        assertThat(b.scans.size() - before).isBetween(22, 24);
        List<Long> sends = b.device.scanSendTimes;
        long gap = sends.get(sends.size() - 1) - sends.get(sends.size() - 2);
        assertThat(gap).isEqualTo(8 * 26_640_000L);
    }

    @Test
    void stampsReadingZeroAtTheStartOfTheFirstRotation() {
        DriverBench b = started(Lms200Settings.defaults());
        assertThat(b.runUntil(() -> b.scans.size() >= 3, ms(10_000))).isTrue();
        LaserRangeScanData s = b.scans.get(2);
        // the device started sending at a scan boundary, right after rotation 2 ended
        long sent = b.device.scanSendTimes.get(b.device.scanSendTimes.size() - 1);
        long expected = sent - 2 * ScanConverter.ROTATION_NANOS;
        assertThat((double) s.acquisitionNanos()).isCloseTo(expected, within(1.0 * MS));
        assertThat(s.interlaceOffsetNanos()).isEqualTo(ScanConverter.ROTATION_NANOS);
        assertThat(s.rangeMm(5)).isEqualTo(1005);
    }

    @Test
    void specialCodesArriveAsStates() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.scanWords = n -> {
            int[] w = new int[361];
            java.util.Arrays.fill(w, 2000);
            w[0] = 0x1FFF;
            w[1] = 0x1FF7;
            w[2] = 0x8000 | 1500;
            return w;
        };
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        LaserRangeScanData s = b.scans.get(0);
        assertThat(s.state(0)).isEqualTo(RangeState.NO_ECHO);
        assertThat(s.state(1)).isEqualTo(RangeState.TOO_FAR);
        assertThat(s.state(2)).isEqualTo(RangeState.DAZZLED);
        assertThat(s.state(3)).isEqualTo(RangeState.VALID);
    }

    @Test
    void meanSubrangeValuesAreDecodedAndHandedOnAndAPowerOnOfLen1IsOnlyCounted() {
        DriverBench b = DriverBench.streamingOverTcp();
        byte[] bf = SpecFrames.hex("02 80 0F 00 BF 05 0A 00 0C 00 03 40 E8 03 FF 1F F7 1F 10 4C 5F");
        byte[] shortPowerOn = SpecFrames.hex("02 80 01 00 90 BB 96");
        b.driver.onBytes(bf, 0, bf.length, b.now());
        b.driver.onBytes(shortPowerOn, 0, shortPowerOn.length, b.now());
        assertThat(b.means).hasSize(1);
        assertThat(b.means.get(0).first()).isEqualTo(10);
        assertThat(b.means.get(0).rangeMm(0)).isEqualTo(1000);
        assertThat(b.driver.health().malformed()).isEqualTo(1);
        assertThat(b.warnings).anyMatch(w -> w.contains("malformed 90h"));
        int scans = b.scans.size();
        b.run(Duration.ofSeconds(1));
        assertThat(b.streaming()).as("a short power-on message is no restart").isTrue();
        assertThat(b.scans.size()).isGreaterThan(scans);
        assertThat(b.driver.health().linkLosses()).isZero();
    }

    @Test
    void aStatusRequestInterruptsTheStreamWhichThenGoesOn() {
        DriverBench b = started(Lms200Settings.defaults().withStatusInterval(Duration.ofMillis(700)));
        streamingWithin(b, 10_000);
        b.run(Duration.ofSeconds(6));
        long polls = b.deviceCommands().stream().filter("31"::equals).count();
        assertThat(polls).isGreaterThanOrEqualTo(6); // verify + polls
        assertThat(b.device.scansAborted).isPositive();
        assertThat(b.driver.health().badChecksums() + b.driver.health().parserTimeouts()).isPositive();
        assertThat(b.streaming()).isTrue();
        int before = b.scans.size();
        b.run(Duration.ofSeconds(2));
        assertThat(b.scans.size()).isGreaterThan(before);
        // truncated frames never become scans
        assertThat(b.values).allSatisfy(v -> assertThat(v.count()).isEqualTo(361));
        assertThat(b.driver.health().malformed()).isZero();
        assertThat(b.driver.health().linkLosses()).isZero();
    }

    // ----------------------------------------------------------------- NAK, missed requests

    @Test
    void resendsAfterANakWaitingAtLeast30Ms() {
        DriverBench b = started(Lms200Settings.defaults());
        b.runUntil(() -> b.device.baud == 38400 && b.driver.state() == DriverState.CONFIGURING, ms(10_000));
        b.device.nakNext = 2;
        assertThat(streamingWithin(b, 10_000)).isTrue();
        assertThat(b.nakTimes).hasSize(2);
        for (long nak : b.nakTimes) {
            long resend = b.writeTimes.stream().filter(t -> t > nak).findFirst().orElseThrow();
            assertThat(resend - nak).isGreaterThanOrEqualTo(30 * MS);
        }
        assertThat(b.driver.health().naks()).isEqualTo(2);
        assertThat(b.driver.health().retries()).isGreaterThanOrEqualTo(2);
    }

    @Test
    void resendsARequestTheDeviceMissed() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 38400;
        b.device.ignoreNext = 1; // the first probe is lost
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.written.subList(0, 2)).containsExactly("20 25", "20 25");
        long gap = b.writeTimes.get(1) - b.writeTimes.get(0);
        assertThat(gap).isGreaterThanOrEqualTo(300 * MS).isLessThan(400 * MS);
        assertThat(b.deviceCommands()).isEqualTo(PLAIN_START);
    }

    @Test
    void aRejectedRequestIsNotRetried() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 38400;
        b.device.rejected.add(0x74); // a unit that does not know 74h answers 92h
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.written.stream().filter("74"::equals).count()).isEqualTo(1);
        assertThat(b.warnings).anyMatch(w -> w.contains("cannot read the configuration") && w.contains("92h"));
    }

    // ----------------------------------------------------------------- loss and reconnect

    @Test
    void reconnectsAfterTheLinkIsLost() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        b.dropLink();
        assertThat(b.driver.state()).isEqualTo(DriverState.LINK_DOWN);
        assertThat(b.driver.health().connected()).isFalse();
        assertThat(streamingWithin(b, 10_000)).isTrue();
        assertThat(b.driver.health().reconnects()).isEqualTo(1);
        assertThat(b.driver.health().linkLosses()).isEqualTo(1);
        int before = b.scans.size();
        b.run(Duration.ofSeconds(1));
        assertThat(b.scans.size()).isGreaterThan(before);
    }

    @Test
    void afterALostLinkTheLastKnownRateIsProbedFirst() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        b.dropLink();
        int from = b.written.size();
        streamingWithin(b, 10_000);
        assertThat(b.written.subList(from, b.written.size())).containsExactlyElementsOf(PLAIN_START);
    }

    @Test
    void aDeviceThatLosesPowerIsFoundAgainAfterItComesBack() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        b.device.powerOff();
        assertThat(b.runUntil(() -> b.driver.state() != DriverState.STREAMING, ms(5_000))).isTrue();
        b.run(Duration.ofSeconds(20)); // nobody answers: detection rounds with back-off
        assertThat(b.streaming()).isFalse();
        assertThat(b.warnings).anyMatch(w -> w.contains("no answer at"));
        b.device.powerOn(); // back at 9600
        assertThat(streamingWithin(b, 30_000)).isTrue();
        assertThat(b.device.baud).isEqualTo(38400);
        assertThat(b.driver.health().reconnects()).isEqualTo(1);
    }

    @Test
    void aDeviceAbsentAtStartUpIsWaitedForWithoutEnd() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.powered = false;
        b.start();
        b.run(Duration.ofMinutes(2));
        assertThat(b.driver.state()).isEqualTo(DriverState.DETECTING);
        assertThat(b.warnings.stream().filter(w -> w.contains("no answer at")).count()).isGreaterThan(5);
        assertThat(b.openAttempts).hasSize(1); // the link stays open between detection rounds
        b.device.powerOn();
        assertThat(streamingWithin(b, 30_000)).isTrue();
        assertThat(b.driver.health().reconnects()).isZero(); // it never streamed before
    }

    @Test
    void detectionRoundsBackOffWhileNobodyAnswers() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.powered = false;
        b.start();
        b.run(Duration.ofSeconds(60));
        List<String> waits = b.states.stream().filter(s -> s.contains("probing again in")).toList();
        assertThat(waits.get(0)).endsWith("in 250 ms");
        assertThat(waits.get(1)).endsWith("in 500 ms");
        assertThat(waits.get(waits.size() - 1)).endsWith("in 5000 ms");
    }

    @Test
    void aSlowBootingDeviceBehindTcpIsFoundWithoutReconnecting() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.serial = false;
        b.device.bootDelayNanos = 4_000 * MS; // longer than a detection round
        b.device.powered = false;
        b.device.powerOn(); // a TCP connection powers the emulated scanner on
        b.start();
        assertThat(streamingWithin(b, 20_000)).isTrue();
        assertThat(b.openAttempts).hasSize(1);
    }

    @Test
    void aPowerOnMessageWhileProbingProbesAgainAtOnce() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.serial = false;
        b.device.bootDelayNanos = 100 * MS; // booted between two probes
        b.device.powered = false;
        b.device.powerOn();
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        long messageEnd = 100 * MS + BaudRate.wireNanos(29, 9600); // the 29-byte 90h frame at 9600 Bd
        // the second probe went out right after the 90h, not at the end of the 300 ms ACK wait
        assertThat(b.writeTimes.get(1)).isBetween(messageEnd - MS, messageEnd + 5 * MS);
    }

    @Test
    void onALinkThatIgnoresTheRateTheStatusBlockDecidesAndTheDeviceIsSwitched() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.rateMatters = false; // like a pty without baud checks: the 38400 probe reaches a 9600 device
        b.start();
        assertThat(streamingWithin(b, 10_000)).isTrue();
        assertThat(b.deviceCommands()).containsSubsequence("20 25", "31", "20 40", "31");
        assertThat(b.device.baud).isEqualTo(38400);
        assertThat(b.warnings).anyMatch(w -> w.contains("reports 9600 Bd"));
    }

    @Test
    void linkOpenFailuresBackOffDoublingUpToTheLimit() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.failOpens = 7;
        b.start();
        b.runUntil(() -> b.openAttempts.size() >= 8, ms(60_000));
        List<Long> t = b.openAttempts;
        long[] gaps = new long[t.size() - 1];
        for (int i = 1; i < t.size(); i++) {
            gaps[i - 1] = (t.get(i) - t.get(i - 1)) / MS;
        }
        assertThat(gaps).containsExactly(250, 500, 1000, 2000, 4000, 5000, 5000);
        assertThat(streamingWithin(b, 10_000)).isTrue();
    }

    @Test
    void theBackOffStartsAgainAfterStreamingResumed() {
        DriverBench b = started(Lms200Settings.defaults());
        b.failOpens = 0;
        streamingWithin(b, 10_000);
        b.failOpens = 3;
        b.dropLink();
        streamingWithin(b, 20_000);
        b.dropLink();
        long lost = b.now();
        b.runUntil(() -> b.openAttempts.get(b.openAttempts.size() - 1) > lost, ms(10_000));
        assertThat(b.openAttempts.get(b.openAttempts.size() - 1) - lost).isEqualTo(250 * MS);
    }

    // ----------------------------------------------------------------- TCP

    @Test
    void overTcpTheBaudIsNeitherProbedNorSwitched() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.serial = false;
        b.device.baud = 38400;
        b.start();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.deviceCommands()).isEqualTo(PLAIN_START);
        assertThat(b.baudChanges).isEmpty();
        assertThat(b.driver.health().baud()).isZero();
    }

    @Test
    void overTcpWireTimeUsesTheRateTheScannerReports() {
        DriverBench b = bench(Lms200Settings.defaults()); // configured 38400; the scanner behind TCP runs at 9600
        b.serial = false;
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.warnings).anyMatch(w -> w.contains("runs at 9600 Bd"));
        LaserRangeScanData s = b.scans.get(0);
        long arrival = b.driver.health().lastFrameNanos();
        long expected = arrival - BaudRate.wireNanos(732, 9600) - 2 * ScanConverter.ROTATION_NANOS;
        assertThat(s.acquisitionNanos()).isEqualTo(expected);
    }

    @Test
    void overTcpTheConfiguredRateIsUsedWhenItMatches() {
        DriverBench b = bench(Lms200Settings.defaults().withBaud(BaudRate.B9600));
        b.serial = false;
        b.start();
        assertThat(b.runUntil(() -> b.scans.size() >= 1, ms(10_000))).isTrue();
        assertThat(b.warnings).noneMatch(w -> w.contains("runs at"));
    }

    @Test
    void onASerialLineAPauseInsideAFrameLongerThanTheTimeoutLosesThatFrame() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.device.baud = 38400;
        b.device.pauseInsideScanNanos = 100 * MS;
        b.start();
        streamingWithin(b, 5_000);
        b.run(Duration.ofSeconds(3));
        assertThat(b.scans).isEmpty();
        assertThat(b.driver.health().parserTimeouts()).isPositive();
    }

    @Test
    void overTcpTheReceiverToleratesLongerPausesInsideAFrame() {
        DriverBench b = bench(Lms200Settings.defaults().withBaud(BaudRate.B9600));
        b.serial = false;
        b.device.pauseInsideScanNanos = 100 * MS;
        b.start();
        streamingWithin(b, 5_000);
        b.run(Duration.ofSeconds(5));
        assertThat(b.scans).hasSizeGreaterThanOrEqualTo(4);
        assertThat(b.driver.health().parserTimeouts()).isZero();
    }

    @Test
    void aPowerOnMessageWhileStreamingStartsDetectionAgain() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.serial = false;
        b.device.baud = 38400;
        b.start();
        streamingWithin(b, 5_000);
        b.device.powerOff();
        b.device.powerOn(); // sends 90h after its boot delay
        assertThat(b.runUntil(() -> b.warnings.stream().anyMatch(w -> w.contains("restarted")), ms(5_000))).isTrue();
        assertThat(streamingWithin(b, 5_000)).isTrue();
        assertThat(b.driver.health().reconnects()).isEqualTo(1);
    }

    // ----------------------------------------------------------------- close

    @Test
    void closeStopsTheStreamAndRestores9600() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        b.driver.requestClose(b.now());
        assertThat(b.runUntil(b.driver::isClosed, ms(5_000))).isTrue();
        List<String> cmds = b.deviceCommands();
        assertThat(cmds.subList(cmds.size() - 2, cmds.size())).containsExactly("20 25", "20 42");
        assertThat(b.device.streaming).isFalse();
        assertThat(b.device.baud).isEqualTo(9600);
        assertThat(b.hostBaud).isEqualTo(9600);
        assertThat(b.linkOpen).isFalse();
        assertThat(b.driver.nextDeadlineNanos()).isEqualTo(Long.MAX_VALUE);
    }

    @Test
    void closeOfAnUnansweringDeviceEndsWithinBoundedTime() {
        DriverBench b = started(Lms200Settings.defaults());
        streamingWithin(b, 10_000);
        b.device.powerOff();
        b.driver.requestClose(b.now());
        assertThat(b.runUntil(b.driver::isClosed, ms(15_000))).isTrue();
    }

    @Test
    void closeWhileTheLinkIsDownIsImmediate() {
        DriverBench b = bench(Lms200Settings.defaults());
        b.failOpens = 100;
        b.start();
        b.run(Duration.ofSeconds(1));
        b.driver.requestClose(b.now());
        assertThat(b.driver.isClosed()).isTrue();
    }
}
