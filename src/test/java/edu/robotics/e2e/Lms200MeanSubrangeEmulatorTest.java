package edu.robotics.e2e;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.data.RangeState;
import edu.robotics.lms200.Lms200Commands;
import edu.robotics.lms200.Lms200Replies;
import edu.robotics.lms200.Lms200Reply;
import edu.robotics.lms200.MeanSubrangeValues;
import edu.robotics.lms200.MeasuredValues;
import edu.robotics.lms200.MeasuringMode;
import edu.robotics.lms200.Telegram;
import edu.robotics.lms200.TelegramParser;
import java.io.IOException;
import java.io.InputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.function.Predicate;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.extension.ExtendWith;

/**
 * The driver's BFh decoder (mean values of a sub-range) on what the Python emulator sends for
 * {@code 3F n first last} and in operating mode {@code 20 28}: the telegrams decode, say what was asked
 * for, and their means agree with a single scan of the same still room. Skipped when the emulator's
 * Python is not set up.
 */
@ExtendWith(EmulatorProcess.StderrOnFailure.class)
class Lms200MeanSubrangeEmulatorTest {
    private static final Duration WAIT = Duration.ofSeconds(10);
    private static final int FIRST = 170;
    private static final int LAST = 192;

    @BeforeEach
    void needsTheEmulator() {
        EmulatorProcess.assumeAvailable();
    }

    private static EmulatorProcess emulator() throws IOException {
        return EmulatorProcess.builder().world("sim/worlds/empty_room.world").lms200("tcp://127.0.0.1:0").seed(3)
                .arg("--lms-boot-delay", "0").start();
    }

    /** Device telegrams read from a socket through the driver's parser. */
    private static final class Reader {
        private final Socket socket;
        private final List<Telegram> telegrams = new ArrayList<>();
        private final TelegramParser parser = new TelegramParser(new TelegramParser.Listener() {
            @Override
            public void telegram(byte[] frame, int offset, int length, long position) {
                telegrams.add(Telegram.ofCheckedFrame(frame, offset, length));
            }
        });

        Reader(Socket socket) {
            this.socket = socket;
        }

        /** Reads until a telegram matching {@code wanted} has arrived; returns it and forgets everything before. */
        Telegram await(Predicate<Telegram> wanted) throws IOException {
            long deadline = System.nanoTime() + WAIT.toNanos();
            byte[] buf = new byte[4096];
            InputStream in = socket.getInputStream();
            while (true) {
                for (int i = 0; i < telegrams.size(); i++) {
                    if (wanted.test(telegrams.get(i))) {
                        Telegram t = telegrams.get(i);
                        telegrams.subList(0, i + 1).clear();
                        return t;
                    }
                }
                long left = (deadline - System.nanoTime()) / 1_000_000;
                assertThat(left).as("a matching telegram within %s (got %s)", WAIT, telegrams).isPositive();
                socket.setSoTimeout((int) left);
                try {
                    int n = in.read(buf);
                    assertThat(n).as("the emulator closed the connection").isPositive();
                    parser.feed(buf, 0, n, System.nanoTime());
                } catch (SocketTimeoutException e) {
                    // the deadline check above reports it
                }
            }
        }
    }

    private static void send(Socket s, byte[] frame) throws IOException {
        s.getOutputStream().write(frame);
        s.getOutputStream().flush();
    }

    private static Lms200Reply decode(Telegram t) {
        return Lms200Replies.decode(t, MeasuringMode.MODE_00);
    }

    private static void assertMeansAgreeWithTheScan(MeanSubrangeValues m, MeasuredValues scan) {
        assertThat(m.first()).isEqualTo(FIRST);
        assertThat(m.last()).isEqualTo(LAST);
        assertThat(m.count()).isEqualTo(LAST - FIRST + 1);
        assertThat(m.unit()).isEqualTo(scan.unit());
        for (int i = 0; i < m.count(); i++) {
            int beam = FIRST - 1 + i;
            assertThat(m.state(i)).as("value %d", FIRST + i).isEqualTo(scan.state(beam));
            if (m.state(i) == RangeState.VALID) {
                // noise sigma 5 mm: a mean of still readings is within a few sigma of any one of them
                assertThat(Math.abs(m.rangeMm(i) - scan.rangeMm(beam))).as("value %d", FIRST + i).isLessThanOrEqualTo(30);
            }
        }
    }

    /** Connects to the scanner, waits for its power-on message and reads one complete scan of the room. */
    private static MeasuredValues connectAndScan(EmulatorProcess emu, Socket s, Reader r) throws IOException {
        s.connect(emu.tcpAddress("lms200"), 5000);
        r.await(t -> t.code() == Lms200Replies.POWER_ON);
        send(s, Lms200Commands.broadcast().requestScan());
        return (MeasuredValues) decode(r.await(t -> t.code() == MeasuredValues.CODE));
    }

    @Test
    void aMeanSubrangeRequestIsAnsweredWithABfhTelegramThatDecodes() throws IOException {
        Lms200Commands commands = Lms200Commands.broadcast();
        try (EmulatorProcess emu = emulator(); Socket s = new Socket()) {
            Reader r = new Reader(s);
            MeasuredValues scan = connectAndScan(emu, s, r);
            send(s, commands.requestMeanSubrange(4, FIRST, LAST));
            Lms200Reply reply = decode(r.await(t -> t.code() == MeanSubrangeValues.CODE));
            assertThat(reply).isInstanceOf(MeanSubrangeValues.class);
            MeanSubrangeValues m = (MeanSubrangeValues) reply;
            assertThat(m.scansAveraged()).isEqualTo(4);
            assertThat(m.hasRealTimeIndices()).isFalse();
            assertMeansAgreeWithTheScan(m, scan);
        }
    }

    @Test
    void operatingMode2028StreamsBfhTelegramsThatDecode() throws IOException {
        Lms200Commands commands = Lms200Commands.broadcast();
        try (EmulatorProcess emu = emulator(); Socket s = new Socket()) {
            Reader r = new Reader(s);
            MeasuredValues scan = connectAndScan(emu, s, r);
            send(s, commands.streamMeanSubrange(2, FIRST, LAST));
            Lms200Replies.ModeSwitch ok = (Lms200Replies.ModeSwitch) decode(
                    r.await(t -> t.code() == Lms200Replies.MODE_SWITCH));
            assertThat(ok.ok()).as("the emulator accepts 20 28").isTrue();
            for (int i = 0; i < 3; i++) {
                MeanSubrangeValues m = (MeanSubrangeValues) decode(r.await(t -> t.code() == MeanSubrangeValues.CODE));
                assertThat(m.scansAveraged()).isEqualTo(2);
                assertMeansAgreeWithTheScan(m, scan);
            }
            send(s, commands.valuesOnRequest());
            assertThat(((Lms200Replies.ModeSwitch) decode(r.await(t -> t.code() == Lms200Replies.MODE_SWITCH))).ok())
                    .isTrue();
        }
    }
}
