package edu.robotics.lms200;

import java.io.ByteArrayOutputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.function.IntFunction;

/**
 * A scripted LMS200 on a simulated serial line, for driver tests on a manual clock. It follows the
 * device checklist of spec §24 closely enough to exercise every driver path: 9600 Bd after power-on,
 * ACK before each reply, NAK on a bad checksum, replies to a baud switch at the old rate, streaming
 * paced by the {@code ceil(wire / scan) * scan} model, and a host telegram aborting a B0h mid-frame.
 * Bytes go out in small chunks through {@link DriverBench}, which delivers them to the driver at
 * their wire-time arrival and garbles them when the two ends disagree on the baud rate. Its telegrams
 * are built by {@link SpecFrames} from the spec alone (no vector file, not the production encoder).
 */
final class SimulatedLms200 {
    static final long MS = 1_000_000L;
    private static final byte ACK = 0x06;
    private static final byte NAK = 0x15;
    private static final int CHUNK = 16;

    private final DriverBench bench;

    int baud = 9600;
    boolean powered = true;
    /** Requests are ignored until the power-on message has gone out (as the emulator does). */
    boolean booted = true;
    boolean streaming;
    boolean installation;
    int angle = 180;
    int resolution = 50;
    byte[] config = SpecFrames.hex(SpecFrames.DEFAULT_CONFIGURATION);
    String type = SpecFrames.TYPE;
    long ackDelayNanos = 2 * MS;
    long replyDelayNanos = 20 * MS;
    long bootDelayNanos = 500 * MS;
    /** Values of scan n, in device units (the unit bits come from the configuration). */
    IntFunction<int[]> scanWords = n -> {
        int[] w = new int[valueCount()];
        for (int i = 0; i < w.length; i++) {
            w[i] = 1000 + i;
        }
        return w;
    };

    /** Corrupt this many of the next host telegrams: answer NAK. */
    int nakNext;
    /** Miss this many of the next host telegrams entirely (TL: a request can be missed during a rotation). */
    int ignoreNext;
    /** Refuse every 3Bh with BB 00. */
    boolean refuseVariant;
    /** A pause inside every measured-value frame, after its first 160 bytes (a congested bridge). */
    long pauseInsideScanNanos;
    /** Command codes answered with 92h. */
    final java.util.Set<Integer> rejected = new java.util.HashSet<>();

    /** Host commands understood, as hex text without the frame: "20 25", "31", ... */
    final List<String> received = new ArrayList<>();
    /** When each B0h started to go out, and its scan number. */
    final List<Long> scanSendTimes = new ArrayList<>();
    int scansStarted;
    int scansAborted;

    private long uartFreeAt;
    private Transmission current;
    private long nextScanBoundary = Long.MAX_VALUE;

    /** One device-to-host transmission, abortable. */
    final class Transmission {
        boolean aborted;
        final boolean abortable;

        Transmission(boolean abortable) {
            this.abortable = abortable;
        }
    }

    SimulatedLms200(DriverBench bench) {
        this.bench = bench;
    }

    int valueCount() {
        return angle * 100 / resolution + 1;
    }

    long scanTimeNanos() {
        return (100 / resolution) * 13_320_000L;
    }

    // ----------------------------------------------------------------- power

    void powerOff() {
        powered = false;
        streaming = false;
        if (current != null) {
            current.aborted = true;
        }
        nextScanBoundary = Long.MAX_VALUE;
    }

    /** Power on: 9600 Bd, values on request, default variant; the 90h message after the boot delay. */
    void powerOn() {
        powered = true;
        booted = false;
        baud = 9600;
        streaming = false;
        installation = false;
        angle = 180;
        resolution = 50;
        long t = bench.now() + bootDelayNanos;
        bench.at(t, () -> {
            if (powered) {
                send(frame(0x90, type.getBytes(StandardCharsets.US_ASCII)), false);
                booted = true;
            }
        });
    }

    // ----------------------------------------------------------------- receiving

    /** A host telegram arrived completely; {@code senderBaud} is the rate it was sent at. */
    void receive(byte[] frame, int senderBaud) {
        if (!powered || !booted || (senderBaud != baud && bench.rateMatters)) {
            return; // at the wrong rate the UART sees framing errors: the telegram is lost
        }
        if (current != null && current.abortable && !current.aborted) {
            current.aborted = true; // TL p24: host requests interrupt every transmission
            scansAborted++;
            uartFreeAt = bench.now();
        }
        if (ignoreNext > 0) {
            ignoreNext--;
            return;
        }
        byte[] p = SpecFrames.payloadOf(frame);
        if (p == null || nakNext > 0) {
            if (p != null) {
                nakNext--;
            }
            sendAfter(ackDelayNanos, new byte[] {NAK}, false);
            return;
        }
        received.add(SpecFrames.hex(p));
        sendAfter(ackDelayNanos, new byte[] {ACK}, false);
        bench.at(bench.now() + replyDelayNanos, () -> reply(p));
    }

    private void reply(byte[] p) {
        if (!powered) {
            return;
        }
        int cmd = p[0] & 0xFF;
        if (rejected.contains(cmd)) {
            send(frame(0x92, new byte[0]), false);
            return;
        }
        switch (cmd) {
            case 0x20 -> modeSwitch(p);
            case 0x31 -> send(frame(0xB1, statusBlock()), false);
            case 0x3A -> send(frame(0xBA, type.getBytes(StandardCharsets.US_ASCII)), false);
            case 0x74 -> send(frame(0xF4, config), false);
            case 0x77 -> {
                if (!installation) {
                    send(frame(0x92, new byte[0]), false);
                    return;
                }
                System.arraycopy(p, 1, config, 0, Math.min(config.length, p.length - 1));
                byte[] d = new byte[config.length + 1];
                d[0] = 1;
                System.arraycopy(config, 0, d, 1, config.length);
                send(frame(0xF7, d), false);
            }
            case 0x3B -> {
                int a = (p[1] & 0xFF) | (p[2] & 0xFF) << 8;
                int r = (p[3] & 0xFF) | (p[4] & 0xFF) << 8;
                boolean ok = !refuseVariant && !streaming && ScanVariant.of(a, r).isPresent();
                if (ok) {
                    angle = a;
                    resolution = r;
                }
                send(frame(0xBB, new byte[] {(byte) (ok ? 1 : 0), (byte) angle, (byte) (angle >>> 8),
                    (byte) resolution, (byte) (resolution >>> 8)}), false);
            }
            case 0x30 -> send(scanFrame(), true);
            default -> send(frame(0x92, new byte[0]), false);
        }
    }

    private void modeSwitch(byte[] p) {
        int sub = p[1] & 0xFF;
        switch (sub) {
            case 0x24 -> {
                installation = false;
                send(frame(0xA0, new byte[] {0}), false);
                startStreaming();
            }
            case 0x25 -> {
                installation = false;
                streaming = false;
                nextScanBoundary = Long.MAX_VALUE;
                send(frame(0xA0, new byte[] {0}), false);
            }
            case 0x00 -> {
                boolean ok = new String(Arrays.copyOfRange(p, 2, p.length), StandardCharsets.US_ASCII).equals("SICK_LMS");
                installation = ok;
                send(frame(0xA0, new byte[] {(byte) (ok ? 0 : 1)}), false);
            }
            case 0x40, 0x41, 0x42, 0x48 -> {
                int newBaud = switch (sub) {
                    case 0x40 -> 38400;
                    case 0x41 -> 19200;
                    case 0x42 -> 9600;
                    default -> 500000;
                };
                long done = send(frame(0xA0, new byte[] {0}), false);
                bench.at(done, () -> baud = newBaud); // the reply goes out at the old rate
            }
            default -> send(frame(0x92, new byte[0]), false);
        }
    }

    private void startStreaming() {
        streaming = true;
        long boundary = bench.now() + scanTimeNanos();
        nextScanBoundary = boundary;
        bench.at(boundary, this::scanBoundary);
    }

    private void scanBoundary() {
        if (!powered || !streaming || bench.now() != nextScanBoundary) {
            return;
        }
        if (bench.now() >= uartFreeAt) {
            scanSendTimes.add(bench.now());
            scansStarted++;
            send(scanFrame(), true);
        }
        nextScanBoundary = bench.now() + scanTimeNanos();
        bench.at(nextScanBoundary, this::scanBoundary);
    }

    byte[] scanFrame() {
        return SpecFrames.scan(scanWords.apply(scansStarted), config[6] & 0x03);
    }

    private byte[] statusBlock() {
        return SpecFrames.statusBytes(new SpecFrames.Status(streaming ? 0x24 : installation ? 0x00 : 0x25,
                config[5] & 0xFF, angle, resolution, SpecFrames.baudCode(baud), config[6] & 0xFF));
    }

    static byte[] frame(int code, byte[] data) {
        return SpecFrames.reply(code, data);
    }

    // ----------------------------------------------------------------- sending

    private void sendAfter(long delay, byte[] bytes, boolean abortable) {
        bench.at(bench.now() + delay, () -> {
            if (powered) {
                send(bytes, abortable);
            }
        });
    }

    /** Queues bytes on the UART; returns when the last one will have left. */
    long send(byte[] bytes, boolean abortable) {
        long t = Math.max(bench.now(), uartFreeAt);
        Transmission tx = new Transmission(abortable);
        if (abortable) {
            current = tx;
        }
        int sentAtBaud = baud;
        for (int off = 0; off < bytes.length; off += CHUNK) {
            byte[] chunk = Arrays.copyOfRange(bytes, off, Math.min(bytes.length, off + CHUNK));
            t += BaudRate.wireNanos(chunk.length, sentAtBaud);
            if (abortable && off == 10 * CHUNK) {
                t += pauseInsideScanNanos;
            }
            bench.at(t, () -> {
                if (!tx.aborted && powered) {
                    bench.deliverToHost(chunk, sentAtBaud);
                }
            });
        }
        uartFreeAt = t;
        return t;
    }

    /** Everything this device sent as one stream would look like: for assertions on frames. */
    static byte[] concat(List<byte[]> parts) {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        parts.forEach(o::writeBytes);
        return o.toByteArray();
    }
}
