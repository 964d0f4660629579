package edu.robotics.arcos;

import edu.robotics.framework.testkit.Eventually;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;

import edu.robotics.framework.Resource;
import edu.robotics.framework.data.BaseState;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.io.ByteLink;
import edu.robotics.io.ByteLinks;
import java.io.IOException;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.function.BooleanSupplier;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * The device with its real link worker against a fake robot on a loopback TCP port. These use real
 * threads and the system clock, so they only poll for conditions (with generous deadlines) and
 * never assert on durations; the timing rules are tested on a manual clock in {@link P3atDriverTest}.
 */
class P3atBaseTest {
    private final FakeP3at robot = new FakeP3at();
    private final TestDeviceContext context = new TestDeviceContext();
    private final List<String> written = new CopyOnWriteArrayList<>();
    private final java.util.concurrent.atomic.AtomicInteger writesBlocked = new java.util.concurrent.atomic.AtomicInteger();
    private final java.util.concurrent.CountDownLatch closedLatch = new java.util.concurrent.CountDownLatch(1);
    private volatile boolean blockWrites;
    private volatile boolean linkClosed;
    private FakeRobotServer server;
    private P3atBase base;

    @AfterEach
    void tearDown() throws Exception {
        if (base != null) {
            base.close();
        }
        if (server != null) {
            server.close();
        }
    }

    /** Waits, without polling, for a change the fakes announce (see {@link Eventually}). */
    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        Eventually.await(condition, Duration.ofSeconds(10), what);
    }

    /** Opens real links, recording every command written ("VEL 200"). */
    private ByteLinks.Opener recordingOpener() {
        return (port, baud) -> new RecordingLink(ByteLinks.open(port, baud));
    }

    private P3atBase openOnServer() throws Exception {
        server = new FakeRobotServer(robot);
        context.parameters.set("p3at.port", server.endpoint());
        base = P3atBase.open(context, recordingOpener());
        return base;
    }

    private boolean robot(java.util.function.Predicate<FakeP3at> p) {
        synchronized (robot) {
            return p.test(robot);
        }
    }

    @Test
    void openWaitsForTheHandshakeThenPostsPoseAndStateForEverySip() throws Exception {
        openOnServer();
        assertThat(base.connected()).isTrue();
        assertThat(base.identity()).isEqualTo(new RobotIdentity("P3AT", "Pioneer", "p3at"));
        await(() -> context.space.history(Pose2D.ROBOT_POSE).size() >= 3, "three poses are posted");
        assertThat(context.space.history(BaseState.KEY)).isNotEmpty();
        assertThat(context.space.latest(DeviceHealth.key("p3at"))).isPresent();
    }

    @Test
    void theBytesReadFromTheRobotArePostedForRawRecordings() throws Exception {
        openOnServer();
        await(() -> context.space.history(Pose2D.ROBOT_POSE).size() >= 2, "two poses are posted");
        java.io.ByteArrayOutputStream raw = new java.io.ByteArrayOutputStream();
        for (var post : context.space.history(P3atBase.RAW)) {
            raw.writeBytes(post.value().data());
        }
        // replayed through the real packet reader, the raw bytes hold the robot's status packets
        int[] sips = {0};
        PacketReader reader = new PacketReader((buf, off, len) -> {
            if ((ArcosFrame.id(buf, off) & 0xF0) == 0x30) {
                sips[0]++;
            }
        });
        byte[] bytes = raw.toByteArray();
        reader.feed(bytes, 0, bytes.length);
        assertThat(sips[0]).isGreaterThanOrEqualTo(2);
    }

    @Test
    void theDriveIsProvidedAndMovesTheRobotOnceTheSystemIsActive() throws Exception {
        openOnServer();
        DriveActuator drive = (DriveActuator) context.actuators.get(Resource.DRIVE);
        assertThat(drive).isSameAs(base.drive());
        drive.setVelocity(250, 0);
        base.systemActive();
        await(() -> {
            drive.setVelocity(250, 0); // a task re-commands every cycle
            return robot(r -> r.velMmS == 250);
        }, "the robot drives at 250 mm/s");
        await(() -> context.space.latestValue(Pose2D.ROBOT_POSE).map(p -> p.xMm() > 20).orElse(false),
                "the pose moves forward");
    }

    @Test
    void aDriveCommandGoesOutAtOnceWithoutATickOrBytesFromTheRobot() throws Exception {
        context.clock = new edu.robotics.framework.ManualClock(); // never moves: no tick ever comes due
        robot.sipCycleNanos = Long.MAX_VALUE / 4; // once open, the robot sends nothing
        openOnServer();
        base.systemActive();
        await(() -> robot(r -> r.motorsEnabled), "ENABLE 1 reaches the robot");
        // the link's thread has written ENABLE: it is done with the last bytes it read
        base.drive().setVelocity(250, 0);
        await(() -> robot(r -> r.velMmS == 250), "VEL 250 reaches the robot");
        base.drive().stop();
        await(() -> robot(r -> r.velMmS == 0), "the stop reaches the robot");
    }

    @Test
    void systemStoppingHasWrittenStopEnableZeroCloseWhenItReturns() throws Exception {
        openOnServer();
        base.systemActive();
        await(() -> {
            base.drive().setVelocity(300, 0);
            return robot(r -> r.velMmS == 300);
        }, "the robot drives");
        written.clear();
        base.systemStopping();
        // already on the wire when the call returns, not left for the link thread
        assertThat(written).containsExactly("STOP", "ENABLE 0", "CLOSE 1");
        await(() -> robot(r -> r.closes == 1 && r.velMmS == 0 && !r.motorsEnabled), "the robot is stopped and closed");
    }

    @Test
    void closeWithoutSystemStoppingStillStopsTheRobot() throws Exception {
        openOnServer();
        base.systemActive();
        await(() -> written.contains("ENABLE 1"), "the link thread enables the motors");
        written.clear();
        base.close();
        assertThat(written).containsExactly("STOP", "ENABLE 0", "CLOSE 1");
        base = null;
    }

    @Test
    void systemStoppingDoesNotHangOnALinkThatTakesNoBytes() throws Exception {
        openOnServer();
        base.systemActive();
        blockWrites = true; // e.g. a wedged USB adapter: every write blocks until the port is closed
        await(() -> writesBlocked.get() > 0, "the link thread is stuck in a write");
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> base.systemStopping());
        assertThat(linkClosed).isTrue();
    }

    @Test
    void aDroppedConnectionIsReestablishedAndCounted() throws Exception {
        openOnServer();
        base.systemActive();
        server.dropClient();
        await(() -> server.connections.get() >= 2 && base.connected(), "the base reconnects");
        await(() -> context.space.latestValue(DeviceHealth.key("p3at")).map(h -> h.reconnects() == 1 && h.connected())
                .orElse(false), "health shows one reconnect");
        await(() -> robot(r -> r.motorsEnabled), "motors are enabled again");
    }

    @Test
    void withoutAPortTheSimulatorPortIsTriedFirstThenTheSerialDevice() throws Exception {
        server = new FakeRobotServer(robot);
        List<String> attempts = new CopyOnWriteArrayList<>();
        context.parameters.set("p3at.serial_device", "/dev/ttyTEST0").set("p3at.baud", 19200);
        base = P3atBase.open(context, (port, baud) -> {
            attempts.add(port + "@" + baud);
            if (port.equals(P3atConfig.SIMULATOR_PORT)) {
                throw new IOException("Connection refused");
            }
            return ByteLinks.open(server.endpoint(), baud); // stands in for the serial robot
        });
        assertThat(attempts).containsExactly("tcp://localhost:8101@19200", "/dev/ttyTEST0@19200");
        assertThat(base.connected()).isTrue();
    }

    @Test
    void aRobotOfAnUnknownSubclassFailsOpenWithAClearMessage() throws Exception {
        robot.identity = new RobotIdentity("box1", "Pioneer", "box");
        server = new FakeRobotServer(robot);
        context.parameters.set("p3at.port", server.endpoint());
        assertThatThrownBy(() -> P3atBase.open(context, recordingOpener())).isInstanceOf(IOException.class)
                .hasMessageContaining("subclass 'box'").hasMessageContaining("p3at, p3at-sh");
        assertThat(written).noneMatch(w -> w.endsWith("OPEN 1"));
    }

    @Test
    void noRobotFailsOpenAfterTheConnectTimeoutNamingThePorts() {
        context.parameters.set("p3at.connect_timeout_s", 0.3).set("p3at.serial_device", "/dev/ttyNONE");
        assertThatThrownBy(() -> P3atBase.open(context, (port, baud) -> {
            throw new IOException("no such device");
        })).isInstanceOf(IOException.class).hasMessageContaining("no P3AT answered")
                .hasMessageContaining("tcp://localhost:8101").hasMessageContaining("/dev/ttyNONE");
    }

    @Test
    void withAZeroConnectTimeoutOpenReturnsAtOnceAndConnectsInTheBackground() throws Exception {
        server = new FakeRobotServer(robot);
        context.parameters.set("p3at.port", server.endpoint()).set("p3at.connect_timeout_s", 0);
        base = P3atBase.open(context, recordingOpener());
        await(base::connected, "the base connects in the background");
    }

    @Test
    void aBadPortIsAConfigurationErrorNamingTheParameterAndItsOrigin() {
        context.parameters.set("p3at.port", "udp://robot:1");
        assertThatThrownBy(() -> P3atBase.open(context, recordingOpener()))
                .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("p3at.port (test.conf:1)");
    }

    /** A link wrapper that records each command written, and can be made to block every write until closed. */
    private final class RecordingLink implements ByteLink {
        private final ByteLink inner;

        RecordingLink(ByteLink inner) {
            this.inner = inner;
        }

        @Override
        public int read(byte[] buffer, int offset, int len, Duration timeout) throws IOException {
            return inner.read(buffer, offset, len, timeout);
        }

        @Override
        public void write(byte[] data, int offset, int len) throws IOException {
            if (blockWrites) {
                writesBlocked.incrementAndGet();
                Eventually.changed();
                try {
                    closedLatch.await();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                }
                throw new edu.robotics.io.LinkLostException("closed while writing");
            }
            // recorded before the robot can have them: a test that saw the robot react finds them here
            PacketReader split = new PacketReader((b, o, l) -> written.add(CommandPacket.decode(b, o, l).toString()));
            split.feed(data, offset, len);
            inner.write(data, offset, len);
        }

        @Override
        public boolean hasBaudRate() {
            return inner.hasBaudRate();
        }

        @Override
        public void setBaudRate(int baud) throws IOException {
            inner.setBaudRate(baud);
        }

        @Override
        public int baudRate() {
            return inner.baudRate();
        }

        @Override
        public void discardInput() throws IOException {
            inner.discardInput();
        }

        @Override
        public String description() {
            return inner.description();
        }

        @Override
        public void close() {
            linkClosed = true;
            closedLatch.countDown();
            inner.close();
        }
    }
}
