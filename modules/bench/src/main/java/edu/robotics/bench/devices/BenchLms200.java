package edu.robotics.bench.devices;

import edu.robotics.lms200.BaudRate;
import edu.robotics.lms200.Telegram;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.Arrays;
import java.util.HexFormat;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.TimeUnit;

/**
 * A SICK LMS200 for the latency benchmarks, in real time on a {@link DeviceEnd}: it answers the
 * driver's start-up sequence (probe {@code 20 25}, status {@code 31}, type {@code 3A},
 * configuration {@code 74}, variant {@code 3B}, stream {@code 20 24}; ACK before every reply, as the
 * scanner does) from its own thread, and while streaming sends a B0h telegram only when the
 * benchmark asks ({@link #sendScan}), so each scan's last byte has a known time. It is no protocol
 * reference: the corner cases are the driver tests' {@code SimulatedLms200}. Unit mm, measuring mode
 * 00h (8 m), 180 degrees; it reports 38400 Bd until the driver switches it.
 */
public final class BenchLms200 extends DeviceThread {
    private static final byte[] CONFIG = HexFormat.ofDelimiter(" ").parseHex("00 00 70 00 00 00 01 00 00 02 02 00"
            + " 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 00 02 00");
    private static final String TYPE = "LMS200;301063;V02.10 ";

    private final ByteArrayOutputStream pending = new ByteArrayOutputStream();
    private final CountDownLatch streamingStarted = new CountDownLatch(1);
    private volatile boolean streaming;
    private volatile int angle = 180;
    private volatile int resolution = 100;
    // the rate the benchmarks configure (lms200.baud=38400); a pty or TCP link carries any rate
    private volatile int baud = 38400;
    private volatile long requests;

    public BenchLms200(DeviceEnd end) {
        super(end, "bench-lms200");
        startReading();
    }

    /** Waits until the driver has started the stream. */
    public boolean awaitStreaming(long timeoutMs) throws InterruptedException {
        return streamingStarted.await(timeoutMs, TimeUnit.MILLISECONDS);
    }

    /** Host requests answered so far. */
    public long requests() {
        return requests;
    }

    /** Whether the device streams now. */
    public boolean streaming() {
        return streaming;
    }

    /**
     * Sends one B0h telegram of these ranges (mm; one per beam of the set variant).
     *
     * @return {@code System.nanoTime()} right after the operating system took its last byte
     */
    public long sendScan(int[] rangesMm) throws IOException {
        return writeTimed(scanTelegram(rangesMm));
    }

    /** The B0h telegram of a scan, unit mm (count word bits 14-15 = 01). */
    public static byte[] scanTelegram(int[] rangesMm) {
        int countWord = rangesMm.length | 1 << 14;
        byte[] d = new byte[2 + 2 * rangesMm.length];
        d[0] = (byte) countWord;
        d[1] = (byte) (countWord >>> 8);
        for (int i = 0; i < rangesMm.length; i++) {
            int w = Math.max(0, Math.min(0x1FFF, rangesMm[i]));
            d[2 + 2 * i] = (byte) w;
            d[3 + 2 * i] = (byte) (w >>> 8);
        }
        return frame(0xB0, d);
    }

    @Override
    public void close() {
        shutdown();
    }

    @Override
    void received(byte[] buf, int n, long readNanos) {
        pending.write(buf, 0, n);
        byte[] p = pending.toByteArray();
        int used = 0;
        while (p.length - used >= 4) {
            if (p[used] != 0x02) {
                used++; // not a frame start: skip (the driver flushes and probes again)
                continue;
            }
            int len = (p[used + 2] & 0xFF) | (p[used + 3] & 0xFF) << 8;
            if (p.length - used < len + Telegram.OVERHEAD) {
                break;
            }
            byte[] frame = Arrays.copyOfRange(p, used, used + len + Telegram.OVERHEAD);
            used += len + Telegram.OVERHEAD;
            try {
                answer(Telegram.parse(frame).payload());
            } catch (RuntimeException e) {
                write(new byte[] {(byte) Telegram.NAK});
            } catch (IOException e) {
                break; // the driver went away; it reconnects
            }
        }
        pending.reset();
        pending.write(p, used, p.length - used);
    }

    private void answer(byte[] p) throws IOException {
        requests++;
        int cmd = p[0] & 0xFF;
        byte[] reply;
        switch (cmd) {
            case 0x20 -> {
                int sub = p[1] & 0xFF;
                reply = frame(0xA0, new byte[] {0});
                if (sub == 0x24) {
                    streaming = true;
                } else if (sub == 0x25 || sub == 0x00) {
                    streaming = false;
                } else if (sub == 0x40) {
                    baud = 38400;
                } else if (sub == 0x41) {
                    baud = 19200;
                } else if (sub == 0x42) {
                    baud = 9600;
                } else if (sub == 0x48) {
                    baud = 500000;
                }
            }
            case 0x31 -> reply = frame(0xB1, statusBlock());
            case 0x3A -> reply = frame(0xBA, TYPE.getBytes(StandardCharsets.US_ASCII));
            case 0x74 -> reply = frame(0xF4, CONFIG);
            case 0x3B -> {
                angle = (p[1] & 0xFF) | (p[2] & 0xFF) << 8;
                resolution = (p[3] & 0xFF) | (p[4] & 0xFF) << 8;
                reply = frame(0xBB, new byte[] {1, p[1], p[2], p[3], p[4]});
            }
            default -> reply = frame(0x92, new byte[0]);
        }
        writeTogether(new byte[] {(byte) Telegram.ACK}, reply);
        if (streaming) {
            streamingStarted.countDown();
        }
    }

    /** The 152 status bytes (spec §14): mode, variant, rate and unit as set; the rest zero. */
    private byte[] statusBlock() {
        byte[] b = new byte[152];
        System.arraycopy("V02.10 ".getBytes(StandardCharsets.US_ASCII), 0, b, 0, 7);
        // payload offset i is b[i - 1]
        b[8 - 1] = (byte) (streaming ? 0x24 : 0x25);
        b[102 - 1] = CONFIG[5];
        b[107 - 1] = (byte) angle;
        b[108 - 1] = (byte) (angle >>> 8);
        b[109 - 1] = (byte) resolution;
        b[110 - 1] = (byte) (resolution >>> 8);
        int code = BaudRate.of(baud).orElse(BaudRate.B9600).statusCode();
        b[116 - 1] = (byte) code;
        b[117 - 1] = (byte) (code >>> 8);
        b[122 - 1] = CONFIG[6];
        return b;
    }

    private static byte[] frame(int code, byte[] data) {
        byte[] p = new byte[data.length + 2];
        p[0] = (byte) code;
        System.arraycopy(data, 0, p, 1, data.length);
        p[p.length - 1] = 0x10; // status byte: no error
        return Telegram.of(0x80, p).encode();
    }
}
