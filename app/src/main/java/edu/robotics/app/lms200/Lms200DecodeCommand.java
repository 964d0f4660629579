package edu.robotics.app.lms200;

import com.fasterxml.jackson.databind.ObjectMapper;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import edu.robotics.framework.data.RangeState;
import edu.robotics.lms200.ConfigurationBlock;
import edu.robotics.lms200.Lms200Replies;
import edu.robotics.lms200.Lms200Reply;
import edu.robotics.lms200.MeanSubrangeValues;
import edu.robotics.lms200.MeasuredValues;
import edu.robotics.lms200.MeasuringMode;
import edu.robotics.lms200.StatusBlock;
import edu.robotics.lms200.Telegram;
import edu.robotics.lms200.TelegramFormatException;
import edu.robotics.lms200.TelegramParser;
import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.util.EnumMap;
import java.util.HexFormat;
import java.util.Locale;
import java.util.Map;
import java.util.concurrent.Callable;
import java.util.function.IntFunction;
import java.util.function.IntUnaryOperator;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;

/**
 * {@code lms200 decode FILE}: decodes a raw capture of LMS-to-host bytes with the driver's own
 * resynchronising parser and prints one JSON object per telegram, then a summary line. Users debug
 * captures with it; the format is described in docs/lms200.md.
 *
 * <p>B0h values need the measuring mode, which the telegram does not carry: unless {@code --mode}
 * fixes it, decoding starts with mode 00h and follows the F4h, F7h and B1h telegrams in the capture.
 */
@Command(name = "decode", mixinStandardHelpOptions = true,
        description = {"Decode a raw LMS200 capture into JSON lines.",
            "Reads bytes the scanner sent (FILE, or - for standard input) and prints one JSON object per telegram,"
                + " then {\"summary\":{...}}."})
public final class Lms200DecodeCommand implements Callable<Integer> {
    private static final HexFormat HEX = HexFormat.of().withUpperCase();

    @Parameters(index = "0", paramLabel = "FILE", description = "capture file; - for standard input")
    String file;

    @Option(names = "--mode", paramLabel = "HEX",
            description = "measuring mode of the B0h values (00..06, 0F, 3F); default: 00, then whatever F4h/F7h/B1h"
                    + " telegrams in the capture say")
    String mode;

    @Option(names = "--hex", description = "FILE is hex text (bytes as 2-digit tokens, optional 0x, # comments)"
            + " instead of raw bytes")
    boolean hexInput;

    @Option(names = "--events", description = "also print ack, nak, junk, bad_crc and timeout events")
    boolean events;

    @Spec
    CommandSpec spec;

    private final ObjectMapper json = new ObjectMapper();

    @Override
    public Integer call() {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        MeasuringMode fixed = null;
        if (mode != null) {
            fixed = parseMode(mode);
            if (fixed == null) {
                err.println("lms200 decode: --mode " + mode + " is not a measuring mode: expected one of "
                        + "00, 01, 02, 03, 04, 05, 06, 0F, 3F");
                return 2;
            }
        }
        try (InputStream in = open()) {
            decode(in, out, fixed);
        } catch (NoSuchFileException e) {
            err.println("lms200 decode: no such file: " + file);
            return 1;
        } catch (IOException | UncheckedIOException e) {
            err.println("lms200 decode: cannot read " + file + ": " + e.getMessage());
            return 1;
        } catch (IllegalArgumentException e) {
            err.println("lms200 decode: " + e.getMessage());
            return 1;
        }
        out.flush();
        return 0;
    }

    private static MeasuringMode parseMode(String text) {
        try {
            return MeasuringMode.ofCode(Integer.parseInt(text.replaceFirst("^(0x|0X)", "").replaceFirst("[hH]$", ""),
                    16)).orElse(null);
        } catch (NumberFormatException e) {
            return null;
        }
    }

    private InputStream open() throws IOException {
        InputStream raw = "-".equals(file) ? System.in : Files.newInputStream(Path.of(file));
        if (!hexInput) {
            return raw;
        }
        try (raw) {
            return new ByteArrayInputStream(parseHexText(new String(raw.readAllBytes(), StandardCharsets.UTF_8)));
        }
    }

    /** Hex text to bytes: 2-digit tokens separated by blanks or commas, optional 0x, '#' starts a comment. */
    static byte[] parseHexText(String text) {
        java.io.ByteArrayOutputStream b = new java.io.ByteArrayOutputStream();
        String[] lines = text.split("\r?\n", -1);
        for (int ln = 0; ln < lines.length; ln++) {
            String line = lines[ln];
            int hash = line.indexOf('#');
            if (hash >= 0) {
                line = line.substring(0, hash);
            }
            for (String tok : line.trim().split("[\\s,]+")) {
                if (tok.isEmpty()) {
                    continue;
                }
                String t = tok.startsWith("0x") || tok.startsWith("0X") ? tok.substring(2) : tok;
                if (t.length() != 2 || Character.digit(t.charAt(0), 16) < 0 || Character.digit(t.charAt(1), 16) < 0) {
                    throw new IllegalArgumentException("line " + (ln + 1) + ": '" + tok
                            + "' is not a byte (expected two hex digits, e.g. 02 or 0x02)");
                }
                b.write(Integer.parseInt(t, 16));
            }
        }
        return b.toByteArray();
    }

    /** Decodes a whole stream onto {@code out}. */
    void decode(InputStream in, PrintWriter out, MeasuringMode fixedMode) throws IOException {
        Printer printer = new Printer(out, fixedMode);
        TelegramParser parser = new TelegramParser(printer);
        byte[] buf = new byte[64 * 1024];
        int n;
        while ((n = in.read(buf)) > 0) {
            parser.feed(buf, 0, n, 0);
        }
        parser.flush();
        ObjectNode summary = json.createObjectNode();
        ObjectNode s = summary.putObject("summary");
        s.put("frames", parser.frames());
        s.put("format_errors", printer.formatErrors);
        s.put("bad_crc", parser.badChecksums());
        s.put("junk_bytes", parser.junkBytes());
        s.put("acks", parser.acks());
        s.put("naks", parser.naks());
        s.put("timeouts", parser.timeouts());
        s.put("bytes", parser.position());
        println(out, summary);
    }

    private void println(PrintWriter out, ObjectNode node) {
        try {
            out.println(json.writeValueAsString(node));
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static String hex8(int b) {
        return String.format("%02X", b);
    }

    /** Prints each parser finding as it comes. */
    private final class Printer implements TelegramParser.Listener {
        private final PrintWriter out;
        private final MeasuringMode fixedMode;
        private MeasuringMode current;
        /** CRC-valid telegrams whose layout does not fit their reply code (too short, inconsistent). */
        long formatErrors;

        Printer(PrintWriter out, MeasuringMode fixedMode) {
            this.out = out;
            this.fixedMode = fixedMode;
            this.current = fixedMode != null ? fixedMode : MeasuringMode.MODE_00;
        }

        @Override
        public void telegram(byte[] frame, int offset, int length, long position) {
            Telegram t = Telegram.ofCheckedFrame(frame, offset, length);
            ObjectNode o = json.createObjectNode();
            o.put("offset", position);
            o.put("reply", hex8(t.code()));
            o.put("address", hex8(t.address()));
            o.put("status", hex8(t.status()));
            try {
                describe(Lms200Replies.decode(t, current), o);
            } catch (TelegramFormatException e) {
                formatErrors++;
                o.put("error", e.getMessage());
                o.put("data", HEX.formatHex(t.payload()));
            }
            println(out, o);
        }

        private void describe(Lms200Reply reply, ObjectNode o) {
            if (reply instanceof MeasuredValues v) {
                o.put("count", v.count());
                o.put("unit", v.unit().symbol());
                o.put("partial", v.partial());
                o.put("raster", v.raster());
                o.put("measuring_mode", hex8(v.measuringMode().code()));
                indices(o, v.hasRealTimeIndices(), v.scanIndex(), v.telegramIndex());
                ranges(o, v.count(), v::state, v::rangeMm);
            } else if (reply instanceof MeanSubrangeValues m) {
                o.put("scans_averaged", m.scansAveraged());
                o.put("first", m.first());
                o.put("last", m.last());
                o.put("count", m.count());
                o.put("unit", m.unit().symbol());
                o.put("measuring_mode", hex8(m.measuringMode().code()));
                indices(o, m.hasRealTimeIndices(), m.scanIndex(), m.telegramIndex());
                ranges(o, m.count(), m::state, m::rangeMm);
            } else if (reply instanceof StatusBlock s) {
                o.put("firmware", s.firmwareVersion());
                o.put("operating_mode", hex8(s.operatingMode()));
                o.put("defective", s.defective());
                o.put("serial", s.serialNumber());
                o.put("measuring_mode", hex8(s.measuringModeCode()));
                o.put("angle_deg", s.angleDeg());
                o.put("resolution_deg", s.resolutionCentiDeg() / 100.0);
                if (s.baudRate().isPresent()) {
                    o.put("baud", s.baudRate().get().bitsPerSecond());
                } else {
                    o.putNull("baud");
                }
                o.put("permanent_baud", s.permanentBaud());
                o.put("device_address", s.deviceAddress());
                o.put("unit", s.unit().symbol());
                o.put("laser_on", s.laserOn());
                followMode(s.measuringModeCode());
            } else if (reply instanceof Lms200Replies.ModeSwitch m) {
                o.put("result", m.result());
                o.put("ok", m.ok());
            } else if (reply instanceof Lms200Replies.Variant v) {
                o.put("accepted", v.accepted());
                o.put("angle_deg", v.angleDeg());
                o.put("resolution_deg", v.resolutionCentiDeg() / 100.0);
            } else if (reply instanceof Lms200Replies.TypeString ts) {
                o.put("type", ts.type());
            } else if (reply instanceof Lms200Replies.PowerOn p) {
                o.put("type", p.type());
            } else if (reply instanceof Lms200Replies.Configuration c) {
                configuration(c.block(), o);
                followMode(c.block().measuringModeCode());
            } else if (reply instanceof Lms200Replies.ConfigurationWritten w) {
                o.put("accepted", w.accepted());
                configuration(w.block(), o);
                followMode(w.block().measuringModeCode());
            } else if (reply instanceof Lms200Replies.ErrorList e) {
                ArrayNode a = o.putArray("errors");
                for (Lms200Replies.DeviceError d : e.errors()) {
                    ObjectNode x = a.addObject();
                    x.put("type", d.severity());
                    x.put("number", d.number());
                    x.put("current", d.current());
                }
            } else if (reply instanceof Lms200Replies.Other other) {
                o.put("data", HEX.formatHex(other.telegram().payload()));
            }
            // 91h and 92h carry nothing beyond their code and status
        }

        /** {@code ranges_mm} (null for every reading that is no distance) and the count of each state. */
        private void ranges(ObjectNode o, int count, IntFunction<RangeState> state, IntUnaryOperator rangeMm) {
            ArrayNode ranges = o.putArray("ranges_mm");
            Map<RangeState, Integer> counts = new EnumMap<>(RangeState.class);
            for (int i = 0; i < count; i++) {
                RangeState st = state.apply(i);
                counts.merge(st, 1, Integer::sum);
                if (st == RangeState.VALID) {
                    ranges.add(rangeMm.applyAsInt(i));
                } else {
                    ranges.addNull();
                }
            }
            ObjectNode c = o.putObject("states");
            counts.forEach((st, n) -> c.put(st.name().toLowerCase(Locale.ROOT), n));
        }

        private void indices(ObjectNode o, boolean present, int scanIndex, int telegramIndex) {
            if (present) {
                o.put("scan_index", scanIndex);
                o.put("telegram_index", telegramIndex);
            } else {
                o.putNull("scan_index");
                o.putNull("telegram_index");
            }
        }

        private void configuration(ConfigurationBlock b, ObjectNode o) {
            o.put("config", HEX.formatHex(b.bytes()));
            o.put("measuring_mode", hex8(b.measuringModeCode()));
            o.put("unit", b.unit().symbol());
            o.put("realtime_indices", b.realTimeIndices());
        }

        private void followMode(int code) {
            if (fixedMode == null) {
                MeasuringMode.ofCode(code).ifPresent(m -> current = m);
            }
        }

        @Override
        public void ack(long position) {
            event("ack", position, null);
        }

        @Override
        public void nak(long position) {
            event("nak", position, null);
        }

        @Override
        public void junk(long position, int count) {
            event("junk", position, count);
        }

        @Override
        public void badChecksum(long position, int claimedLength) {
            event("bad_crc", position, claimedLength);
        }

        @Override
        public void timeout(long position) {
            event("timeout", position, null);
        }

        private void event(String kind, long position, Integer n) {
            if (!events) {
                return;
            }
            ObjectNode o = json.createObjectNode();
            o.put("event", kind);
            o.put("offset", position);
            if (n != null) {
                o.put(kind.equals("junk") ? "bytes" : "claimed_len", n);
            }
            println(out, o);
        }
    }
}
