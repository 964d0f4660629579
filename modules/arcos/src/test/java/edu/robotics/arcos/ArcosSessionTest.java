package edu.robotics.arcos;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.ManualClock;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;

/** The handshake and the open session against a scripted robot, on a manual clock. */
class ArcosSessionTest {
    private final ManualClock clock = new ManualClock();
    private final FakeP3at robot = new FakeP3at();
    private final List<String> events = new ArrayList<>();
    private final List<Sip> sips = new ArrayList<>();
    private final List<LinkAction> actions = new ArrayList<>();
    private ArcosSession session;

    private ArcosSession start(SessionSettings settings) {
        session = new ArcosSession(settings, new ArcosSession.Events() {
            @Override
            public void identified(RobotIdentity identity, RobotParameters parameters, long nowNanos) {
                events.add("identified " + identity.subclass() + " " + parameters.distConvFactor());
            }

            @Override
            public void opened(RobotIdentity identity, RobotParameters parameters, ConfigPac config, long nowNanos) {
                events.add("opened config=" + (config != null));
            }

            @Override
            public void sip(Sip sip, long nowNanos) {
                sips.add(sip);
            }

            @Override
            public void ended(String reason, boolean permanent, long nowNanos) {
                events.add("ended permanent=" + permanent + ": " + reason);
            }
        }, "fake://robot");
        session.start(clock.nanos());
        pump();
        return session;
    }

    private void pump() {
        for (LinkAction a : session.drainActions()) {
            actions.add(a);
            if (a instanceof LinkAction.Write w) {
                robot.feed(w.bytes(), clock.nanos());
            }
        }
    }

    private void run(Duration d) {
        long end = clock.nanos() + d.toNanos();
        while (clock.nanos() < end) {
            clock.advance(Duration.ofMillis(10));
            robot.tick(clock.nanos());
            byte[] in = robot.drainOutput();
            if (in.length > 0) {
                session.received(in, 0, in.length, clock.nanos());
            }
            session.tick(clock.nanos());
            pump();
        }
    }

    private List<String> sentCommands() {
        return robot.received.stream().map(r -> r.command().toString()).toList();
    }

    @Test
    void handshakeSyncsOpensRequestsConfigAndSwitchesSonarOn() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.OPEN);
        assertThat(sentCommands()).startsWith("PULSE", "OPEN", "CLOSE", "OPEN 1", "CONFIG 1", "SONAR 1");
        assertThat(events).containsExactly("identified p3at 0.465", "opened config=true");
        assertThat(robot.state).isEqualTo(FakeP3at.State.OPEN);
        assertThat(sips).isNotEmpty();
    }

    @Test
    void theSubclassSelectsTheDistanceConversion() {
        robot.identity = new RobotIdentity("P3AT", "Pioneer", "P3AT-SH");
        start(SessionSettings.tcp());
        run(Duration.ofMillis(100));
        assertThat(events.get(0)).isEqualTo("identified p3at-sh 1.0");
        assertThat(session.parameters()).isSameAs(RobotParameters.P3AT_SH);
    }

    @Test
    void anUnknownSubclassEndsTheSessionWithAPermanentErrorNamingIt() {
        robot.identity = new RobotIdentity("box1", "Pioneer", "box");
        start(SessionSettings.tcp());
        run(Duration.ofMillis(100));
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.CLOSED);
        assertThat(events).hasSize(1);
        assertThat(events.get(0)).startsWith("ended permanent=true").contains("'box'").contains("p3at, p3at-sh");
        assertThat(actions).last().isInstanceOfSatisfying(LinkAction.Disconnect.class,
                d -> assertThat(d.permanent()).isTrue());
        assertThat(robot.receivedOf(Command.OPEN)).as("OPEN is never sent to an unknown robot")
                .allMatch(r -> r.stateBefore() != FakeP3at.State.WAIT_OPEN);
    }

    @Test
    void aSipDuringSyncMeansAStaleSessionThatIsClosedBeforeSyncingAgain() {
        robot.startOpen(clock.nanos());
        start(SessionSettings.tcp());
        run(Duration.ofSeconds(2));
        assertThat(session.staleSessionsClosed()).isEqualTo(1);
        assertThat(robot.closes).isEqualTo(1);
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.OPEN);
        List<String> sent = sentCommands();
        int close = sent.indexOf("CLOSE 1");
        assertThat(close).isPositive();
        assertThat(sent.subList(close + 1, sent.size())).startsWith("PULSE", "OPEN", "CLOSE", "OPEN 1");
    }

    @Test
    void anAbsentRobotIsRetriedAndThenGivenUpOnForTheConnectionToBeRetried() {
        robot.answersSync = false;
        start(SessionSettings.tcp());
        run(Duration.ofSeconds(11));
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.CLOSED);
        assertThat(robot.receivedOf(Command.PULSE)).hasSize(10);
        assertThat(events).singleElement().asString().startsWith("ended permanent=false").contains("no reply");
        assertThat(actions).last().isInstanceOfSatisfying(LinkAction.Disconnect.class,
                d -> assertThat(d.retry()).isTrue());
    }

    @Test
    void aSilentSerialRobotIsSentCloseAtEveryBaudThenTheConfiguredBaudIsRestored() {
        robot.answersSync = false;
        start(SessionSettings.serial(9600));
        run(Duration.ofMillis(2050));
        List<Integer> bauds = actions.stream().filter(a -> a instanceof LinkAction.ChangeBaud)
                .map(a -> ((LinkAction.ChangeBaud) a).baud()).toList();
        assertThat(bauds).containsExactly(9600, 38400, 115200, 19200, 57600, 9600);
        assertThat(actions.get(0)).isInstanceOfSatisfying(LinkAction.Write.class,
                w -> assertThat(new String(w.bytes())).isEqualTo("WMS2\r"));
    }

    @Test
    void withoutAConfigPacTheSessionOpensAfterOneSecondOfResends() {
        robot.answersConfig = false;
        start(SessionSettings.tcp());
        run(Duration.ofMillis(1100));
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.OPEN);
        assertThat(events).contains("opened config=false");
        assertThat(robot.receivedOf(Command.CONFIG)).hasSizeBetween(5, 6);
    }

    @Test
    void silenceWhileOpenStopsTheRobotAndEndsTheSession() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        robot.sipCycleNanos = Long.MAX_VALUE / 4; // the robot stops talking
        robot.nextSip = Long.MAX_VALUE / 4;
        robot.received.clear();
        run(Duration.ofMillis(2200));
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.CLOSED);
        assertThat(sentCommands()).containsExactly("STOP", "ENABLE 0", "CLOSE 1");
        assertThat(events).last().asString().contains("no SIP");
    }

    @Test
    void unknownPacketTypesAreSkippedAndCounted() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        long before = sips.size();
        byte[] unknown = ArcosFrame.build(0x77, new byte[] {1, 2, 3});
        session.received(unknown, 0, unknown.length, clock.nanos());
        run(Duration.ofMillis(200));
        assertThat(session.unknownPackets()).isEqualTo(1);
        assertThat(sips.size()).isGreaterThan((int) before);
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.OPEN);
    }

    @Test
    void corruptBytesAreCountedAndTheNextIntactSipIsUsed() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        byte[] sip = robot.sip().encode();
        sip[8] ^= 0x40;
        session.received(sip, 0, sip.length, clock.nanos());
        int before = sips.size();
        run(Duration.ofMillis(100));
        assertThat(session.badChecksums()).isEqualTo(1);
        assertThat(sips.size()).isEqualTo(before + 1);
    }

    @Test
    void aSipBehindATruncatedHeaderIsUsedOnceTheTimeoutPassesEvenWhenNothingMoreArrives() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        int before = sips.size();
        byte[] sip = robot.sip().encode();
        byte[] bytes = new byte[3 + sip.length];
        bytes[0] = (byte) 0xFA;
        bytes[1] = (byte) 0xFB;
        bytes[2] = (byte) 0xC0; // a header whose packet (195 bytes) would run far past the SIP
        System.arraycopy(sip, 0, bytes, 3, sip.length);
        session.received(bytes, 0, bytes.length, clock.nanos());
        for (int i = 0; i < 30 && sips.size() == before; i++) { // the robot says nothing more
            clock.advance(Duration.ofMillis(10));
            session.tick(clock.nanos());
        }
        assertThat(sips).hasSize(before + 1);
        assertThat(session.phase()).isEqualTo(ArcosSession.Phase.OPEN);
    }

    @Test
    void clientCloseSendsStopEnableZeroCloseInThatOrder() {
        start(SessionSettings.tcp());
        run(Duration.ofMillis(300));
        robot.received.clear();
        session.close("shutdown");
        pump();
        assertThat(sentCommands()).containsExactly("STOP", "ENABLE 0", "CLOSE 1");
        assertThat(actions).last().isInstanceOfSatisfying(LinkAction.Disconnect.class,
                d -> assertThat(d.retry()).isFalse());
    }

    @Test
    void commandsAreRefusedBeforeTheSessionIsOpen() {
        robot.answersSync = false;
        start(SessionSettings.tcp());
        assertThat(session.send(Commands.velocity(100))).isFalse();
        assertThat(robot.receivedOf(Command.VEL)).isEmpty();
    }
}
