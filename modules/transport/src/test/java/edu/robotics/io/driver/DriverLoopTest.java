package edu.robotics.io.driver;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.data.DeviceHealth;
import edu.robotics.framework.testkit.Eventually;
import edu.robotics.framework.testkit.TestSystem;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.time.Duration;
import java.util.List;
import java.util.concurrent.ConcurrentLinkedQueue;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.BooleanSupplier;
import java.util.function.Consumer;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.Test;

/**
 * The shared loop with a scripted protocol over in-memory links, run as a module's worker in the
 * real runtime on a manual clock: the link's I/O is real (on the worker thread), the clock moves only
 * when the test advances it, and the test waits on the changes the fakes announce.
 */
class DriverLoopTest {
    private static final Duration LIMIT = Duration.ofSeconds(10);

    private final ConcurrentLinkedQueue<PipeLink> links = new ConcurrentLinkedQueue<>();
    private final AtomicInteger healthReports = new AtomicInteger();
    private TestSystem sys;
    private LoopModule module;

    /** A sensor driving a {@link ScriptedProtocol} over the links the test queues. */
    final class LoopModule extends DriverSensor {
        private final Consumer<DriverLoop.Builder> options;
        volatile ScriptedProtocol protocol;

        LoopModule(Consumer<DriverLoop.Builder> options) {
            this.options = options;
        }

        @Override
        public void declareParameters(ParameterDeclarations p) {
        }

        @Override
        public void configure(ModuleContext ctx) {
            SensorHandover<String> handover = SensorHandover.newestWins(ctx, Key.of("test/pipe", String.class));
            DriverLoop.Builder b = DriverLoop.builder("pipe", ctx.clock(), ctx.logger()).link(baud -> {
                PipeLink next = links.poll();
                if (next == null) {
                    throw new IOException("no device");
                }
                return next;
            }).health(Duration.ofMillis(100), now -> {
                handover.offerHealth(new DeviceHealth("pipe", true, "report " + healthReports.incrementAndGet(), 0,
                        0, 0, 0, now));
                Eventually.changed();
            });
            options.accept(b);
            drive(ctx, "pipe", b.build(link -> protocol = new ScriptedProtocol(link, 9600)), handover);
        }

        @Override
        public void close() throws InterruptedException {
            loop().stop(Duration.ofSeconds(1), Duration.ofSeconds(1));
        }

        DriverLoop driverLoop() {
            return loop();
        }
    }

    private LoopModule start(Consumer<DriverLoop.Builder> options) throws Exception {
        module = new LoopModule(options);
        sys = TestSystem.builder().sensor(module).build();
        return module;
    }

    private LoopModule start() throws Exception {
        return start(b -> { });
    }

    @AfterEach
    void stop() {
        if (module != null && module.protocol != null) {
            module.protocol.endWithoutWaitingForOk = true; // no device answers the close here
        }
        if (sys != null) {
            sys.close();
        }
    }

    private static void await(BooleanSupplier condition, String what) throws InterruptedException {
        Eventually.await(condition, LIMIT, what);
    }

    private boolean saw(String event) {
        ScriptedProtocol p = module.protocol;
        return p != null && p.saw(event);
    }

    private static byte[] ascii(String s) {
        return s.getBytes(StandardCharsets.US_ASCII);
    }

    private static List<String> texts(PipeLink link) {
        return link.writes().stream().map(b -> new String(b, StandardCharsets.US_ASCII)).toList();
    }

    @Test
    void opensTheLinkWhenTheProtocolAsksAndFeedsItWhatArrives() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        start();
        await(() -> saw("opened pipe-1"), "the link is opened");
        link.send(ascii("PING"));
        await(() -> texts(link).contains("PONG"), "the protocol's answer is written");
        assertThat(module.protocol.events).containsSubsequence("start", "opened pipe-1", "bytes PING");
    }

    @Test
    void aWakeUpEndsTheWaitForBytesSoTheProtocolWritesAtOnce() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        // the device sends nothing, no deadline comes on the manual clock, and a read waits up to an hour
        DriverLoop loop = start(b -> b.readSlice(Duration.ofHours(1))).driverLoop();
        await(() -> saw("opened pipe-1"), "the link is opened");
        module.protocol.toSend = "GO";
        loop.wake();
        await(() -> texts(link).contains("GO"), "the protocol's write on the wake-up reaches the link");
    }

    @Test
    void aCloseRequestEndsTheWaitForBytes() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        DriverLoop loop = start(b -> b.readSlice(Duration.ofHours(1))).driverLoop();
        await(() -> saw("opened pipe-1"), "the link is opened");
        loop.requestClose();
        await(() -> texts(link).contains("BYE"), "the close sequence is written without waiting for a read to end");
    }

    @Test
    void aLostLinkIsClosedAndReportedAndOpenedAgainWhenTheProtocolAsks() throws Exception {
        PipeLink first = new PipeLink("pipe-1", 0);
        PipeLink second = new PipeLink("pipe-2", 0);
        links.add(first);
        links.add(second);
        start();
        await(() -> saw("opened pipe-1"), "the first link is opened");
        first.dropPeer();
        await(() -> saw("opened pipe-2"), "the second link is opened");
        assertThat(module.protocol.events).contains("lost: pipe-1: peer gone");
        assertThat(first.isClosed()).isTrue();
    }

    @Test
    void aLinkThatCannotBeOpenedIsReportedAndTriedAgainWhenTheProtocolSays() throws Exception {
        start();
        await(() -> saw("open failed: no device"), "the failed open is reported");
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        assertThat(saw("opened pipe-1")).as("no retry before the protocol's deadline").isFalse();
        sys.advance(Duration.ofMillis(20));
        await(() -> saw("opened pipe-1"), "the link is opened on the retry");
    }

    @Test
    void aCloseRequestRunsTheCloseSequenceAndTheLinkIsClosedWhenItEnds() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        DriverLoop loop = start().driverLoop();
        await(() -> saw("opened pipe-1"), "the link is opened");
        assertThat(loop.requestClose()).as("a link is open").isFalse();
        await(() -> texts(link).contains("BYE"), "the close sequence is written");
        assertThat(loop.awaitFinished(Duration.ofMillis(50))).as("still waiting for the device").isFalse();
        link.send(ascii("OK"));
        assertThat(loop.awaitFinished(LIMIT)).isTrue();
        assertThat(link.isClosed()).isTrue();
    }

    @Test
    void aCloseSequenceThatDoesNotEndIsCutOffAtTheLimit() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        DriverLoop loop = start(b -> b.closeLimit(Duration.ofMillis(100))).driverLoop();
        await(() -> saw("opened pipe-1"), "the link is opened");
        loop.requestClose();
        await(() -> texts(link).contains("BYE"), "the close sequence is written");
        sys.advance(Duration.ofMillis(150)); // the device never answers
        assertThat(loop.awaitFinished(LIMIT)).isTrue();
        assertThat(link.isClosed()).isTrue();
    }

    @Test
    void withoutALinkACloseRequestEndsTheLoopAtOnce() throws Exception {
        DriverLoop loop = start().driverLoop();
        await(() -> saw("open failed: no device"), "the failed open is reported");
        assertThat(loop.requestClose()).as("no link is open").isTrue();
        assertThat(loop.awaitFinished(LIMIT)).isTrue();
    }

    @Test
    void atAPacedRateEveryByteIsWrittenOnItsOwn() throws Exception {
        PipeLink link = new PipeLink("fast", 500_000);
        links.add(link);
        start(b -> b.pacedWrites(500_000, Duration.ofNanos(10_000)));
        await(() -> saw("opened fast"), "the link is opened");
        link.send(ascii("PING"));
        await(() -> link.writes().size() == 4, "four one-byte writes");
        assertThat(texts(link)).containsExactly("P", "O", "N", "G");
    }

    @Test
    void belowThePacedRateAWriteGoesOutWhole() throws Exception {
        PipeLink link = new PipeLink("slow", 9600);
        links.add(link);
        start(b -> b.pacedWrites(500_000, Duration.ofNanos(10_000)));
        await(() -> saw("opened slow"), "the link is opened");
        link.send(ascii("PING"));
        await(() -> !link.writes().isEmpty(), "the answer is written");
        assertThat(texts(link)).containsExactly("PONG");
    }

    @Test
    void aFailedWriteIsReportedAsALostLink() throws Exception {
        PipeLink link = new PipeLink("pipe-1", 0);
        links.add(link);
        start();
        await(() -> saw("opened pipe-1"), "the link is opened");
        link.failWrites();
        link.send(ascii("PING"));
        await(() -> saw("lost: pipe-1: write failed"), "the failed write is reported as a loss");
        assertThat(link.isClosed()).isTrue();
    }

    @Test
    void abortingTheLinkFreesALoopStuckInAWrite() throws Exception {
        PipeLink link = new PipeLink("wedged", 0);
        links.add(link);
        DriverLoop loop = start().driverLoop();
        await(() -> saw("opened wedged"), "the link is opened");
        link.blockWrites();
        link.send(ascii("PING"));
        await(() -> link.blockedWrites() > 0, "the loop thread blocks in the write of its answer");
        assertThat(loop.abortLink()).isTrue();
        await(() -> saw("lost: wedged: write failed"), "the loop is free again and reports the loss");
    }

    @Test
    void healthIsReportedAtStartAndOncePerPeriodOnTheClock() throws Exception {
        start();
        await(() -> healthReports.get() >= 1, "the first report");
        int before = healthReports.get();
        sys.advance(Duration.ofMillis(150));
        await(() -> healthReports.get() > before, "a report once the period has passed");
    }

    @Test
    void afterTheCloseSequenceASerialLinkLingersUntilTheFarEndCloses() throws Exception {
        PipeLink link = new PipeLink("robot", 9600);
        links.add(link);
        DriverLoop loop = start(b -> b.lingerAfterClose(Duration.ofSeconds(30))).driverLoop();
        await(() -> saw("opened robot"), "the link is opened");
        module.protocol.endWithoutWaitingForOk = true;
        loop.requestClose();
        assertThat(loop.awaitClosed(LIMIT)).as("the close sequence is done").isTrue();
        assertThat(texts(link)).contains("BYE");
        assertThat(link.isClosed()).as("still open for the far end to read").isFalse();
        link.dropPeer();
        assertThat(loop.awaitFinished(LIMIT)).isTrue();
        assertThat(link.isClosed()).isTrue();
    }

    @Test
    void aLinkWithoutABaudRateIsClosedRightAfterTheCloseSequence() throws Exception {
        // a socket's close still delivers what was written: no reason to linger
        PipeLink link = new PipeLink("tcp robot", 0);
        links.add(link);
        DriverLoop loop = start(b -> b.lingerAfterClose(Duration.ofSeconds(30))).driverLoop();
        await(() -> saw("opened tcp robot"), "the link is opened");
        module.protocol.endWithoutWaitingForOk = true;
        loop.requestClose();
        assertThat(loop.awaitFinished(LIMIT)).isTrue();
        assertThat(texts(link)).contains("BYE");
        assertThat(link.isClosed()).isTrue();
    }

    @Test
    void aProtocolThatThrowsIsMadeAfreshWhenTheWorkerRestarts() throws Exception {
        PipeLink first = new PipeLink("pipe-1", 0);
        PipeLink second = new PipeLink("pipe-2", 0);
        links.add(first);
        links.add(second);
        DriverLoop loop = start().driverLoop();
        await(() -> saw("opened pipe-1"), "the link is opened");
        ScriptedProtocol crashed = module.protocol;
        first.send(ascii("CRASH"));
        await(first::isClosed, "the failed run closes its link");
        assertThat(loop.awaitFinished(Duration.ZERO)).as("a crash is not an end").isFalse();
        // the worker's restart back-off runs on the clock: move it on until the worker has come back
        BooleanSupplier restarted = () -> module.protocol != crashed && saw("opened pipe-2");
        for (int i = 0; i < 100 && !restarted.getAsBoolean(); i++) {
            sys.advance(Duration.ofMillis(100));
            Eventually.holdsWithin(restarted, Duration.ofMillis(100));
        }
        assertThat(restarted.getAsBoolean()).as("a new protocol opens the link again").isTrue();
        assertThat(module.protocol.events).startsWith("start");
    }

    @Test
    void theReportedHealthReachesTheSpaceThroughTheHandover() throws Exception {
        start();
        sys.awaitUntil(() -> sys.latest(DeviceHealth.key("pipe")).isPresent(), LIMIT, "the health is posted");
        assertThat(sys.latest(DeviceHealth.key("pipe")).orElseThrow().state()).startsWith("report ");
        assertThat(sys.space().latest(DeviceHealth.key("pipe")).orElseThrow().source()).isEqualTo("LoopModule");
    }
}
