package edu.robotics.app.lms200;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.lms200.Lms200Replies;
import edu.robotics.lms200.Lms200Vectors;
import edu.robotics.lms200.SpecFrames;
import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.InputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class Lms200DecodeCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new Lms200Command());
        cl.setOut(new PrintWriter(out, true));
        cl.setErr(new PrintWriter(err, true));
        return cl.execute(args);
    }

    private List<JsonNode> lines() throws Exception {
        List<JsonNode> l = new ArrayList<>();
        for (String s : out.toString().split("\n")) {
            if (!s.isBlank()) {
                l.add(JSON.readTree(s));
            }
        }
        return l;
    }

    private Path capture(byte[]... parts) throws Exception {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            b.writeBytes(p);
        }
        Path f = dir.resolve("capture.bin");
        Files.write(f, b.toByteArray());
        return f;
    }

    private static byte[] v(String name) {
        return Lms200Vectors.bytes(name);
    }

    @Test
    void printsOneJsonObjectPerTelegramAndASummary() throws Exception {
        Path f = capture(v("real_lms_a0_00"), v("real_lms_ba_type_v0219"), v("synthetic_b0_361_mm_1000"));
        assertThat(run("decode", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l).hasSize(4);
        assertThat(l.get(0).get("reply").asText()).isEqualTo("A0");
        assertThat(l.get(0).get("ok").asBoolean()).isTrue();
        assertThat(l.get(1).get("type").asText()).isEqualTo("LMS200;S18063;V02.19 ");
        JsonNode b0 = l.get(2);
        assertThat(b0.get("reply").asText()).isEqualTo("B0");
        assertThat(b0.get("count").asInt()).isEqualTo(361);
        assertThat(b0.get("unit").asText()).isEqualTo("mm");
        assertThat(b0.get("partial").asBoolean()).isFalse();
        assertThat(b0.get("ranges_mm")).hasSize(361);
        assertThat(b0.get("ranges_mm").get(0).isInt()).isTrue();
        assertThat(b0.get("ranges_mm").get(0).asInt()).isEqualTo(1000);
        assertThat(b0.get("offset").asLong()).isEqualTo(9 + 29);
        JsonNode summary = l.get(3).get("summary");
        assertThat(summary.get("frames").asInt()).isEqualTo(3);
        assertThat(summary.get("bad_crc").asInt()).isZero();
        assertThat(summary.get("junk_bytes").asInt()).isZero();
    }

    @Test
    void aPowerOnTelegramOfLen1IsAFormatErrorAndTheFramesAfterItAreDecoded() throws Exception {
        Path f = capture(SpecFrames.hex("02 80 01 00 90 BB 96"), SpecFrames.scan361At1000Mm());
        assertThat(run("decode", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l).hasSize(3);
        assertThat(l.get(0).get("reply").asText()).isEqualTo("90");
        assertThat(l.get(0).get("error").asText()).contains("too short").contains("LEN 1");
        assertThat(l.get(1).get("count").asInt()).isEqualTo(361);
        assertThat(l.get(2).get("summary").get("format_errors").asInt()).isEqualTo(1);
        assertThat(l.get(2).get("summary").get("frames").asInt()).isEqualTo(2);
    }

    @Test
    void aShortReplyOfEveryTypeAndLengthIsCountedAndTheScanAfterEachIsDecoded() throws Exception {
        int[] codes = {0xA0, 0xBB, 0xBA, 0x90, 0x91, 0x92, 0xF4, 0xF7, 0xB2, 0xB0, 0xB1, 0xBF, 0xB6};
        Random random = new Random(13);
        ByteArrayOutputStream capture = new ByteArrayOutputStream();
        int shortOnes = 0;
        for (int code : codes) {
            for (int len = 1; len < Lms200Replies.minimumLength(code); len++) {
                byte[] payload = new byte[len];
                random.nextBytes(payload);
                payload[0] = (byte) code;
                capture.writeBytes(SpecFrames.frame(SpecFrames.DEVICE, payload));
                capture.writeBytes(SpecFrames.scan361At1000Mm());
                shortOnes++;
            }
        }
        assertThat(run("decode", capture(capture.toByteArray()).toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.stream().filter(n -> n.has("count") && n.get("count").asInt() == 361)).hasSize(shortOnes);
        assertThat(l.stream().filter(n -> n.has("error"))).hasSize(shortOnes);
        JsonNode summary = l.get(l.size() - 1).get("summary");
        assertThat(summary.get("format_errors").asInt()).isEqualTo(shortOnes);
        assertThat(summary.get("frames").asInt()).isEqualTo(2 * shortOnes);
    }

    @Test
    void decodesMeanSubrangeValues() throws Exception {
        // BFh: means of 5 scans of values 10..12 in mm: 1000, no echo, too far; no indices
        Path f = capture(SpecFrames.hex("02 80 0F 00 BF 05 0A 00 0C 00 03 40 E8 03 FF 1F F7 1F 10 4C 5F"));
        assertThat(run("decode", f.toString())).isZero();
        JsonNode bf = lines().get(0);
        assertThat(bf.get("reply").asText()).isEqualTo("BF");
        assertThat(bf.get("scans_averaged").asInt()).isEqualTo(5);
        assertThat(bf.get("first").asInt()).isEqualTo(10);
        assertThat(bf.get("last").asInt()).isEqualTo(12);
        assertThat(bf.get("unit").asText()).isEqualTo("mm");
        assertThat(bf.get("scan_index").isNull()).isTrue();
        assertThat(bf.get("ranges_mm").get(0).asInt()).isEqualTo(1000);
        assertThat(bf.get("ranges_mm").get(1).isNull()).isTrue();
        assertThat(bf.get("states").get("no_echo").asInt()).isEqualTo(1);
        assertThat(bf.get("states").get("too_far").asInt()).isEqualTo(1);
    }

    @Test
    void invalidReadingsAreNullNotRanges() throws Exception {
        Path f = capture(v("synthetic_b0_361_cm_all_invalid"));
        run("decode", f.toString());
        JsonNode b0 = lines().get(0);
        assertThat(b0.get("unit").asText()).isEqualTo("cm");
        assertThat(b0.get("ranges_mm")).hasSize(361).allMatch(JsonNode::isNull);
        assertThat(b0.get("states").get("no_echo").asInt()).isEqualTo(361);
    }

    @Test
    void countsBadFramesAndJunkAndStillFindsWhatFollows() throws Exception {
        byte[] b0 = v("real_lms_b0_361_mm");
        Path f = capture(Lms200Vectors.hex("55 02 80 FF 13"), Arrays.copyOf(b0, 300), Lms200Vectors.hex("06"),
                v("lms_ba_type_v0210"), Lms200Vectors.hex("15"), v("lms_a0_00_mode_switch_ok"), b0);
        run("decode", f.toString());
        List<JsonNode> l = lines();
        assertThat(l.stream().filter(n -> n.has("reply")).map(n -> n.get("reply").asText()))
                .containsExactly("BA", "A0", "B0");
        JsonNode s = l.get(l.size() - 1).get("summary");
        assertThat(s.get("frames").asInt()).isEqualTo(3);
        assertThat(s.get("bad_crc").asInt() + s.get("junk_bytes").asInt()).isPositive();
        assertThat(s.get("acks").asInt()).isPositive();
        assertThat(s.get("bytes").asInt()).isEqualTo((int) Files.size(f));
    }

    @Test
    void followsTheMeasuringModeOfAConfigurationInTheCapture() throws Exception {
        Path f = capture(v("real_lms_f4_config"), v("real_lms_b0_361_mm"));
        run("decode", f.toString());
        JsonNode b0 = lines().get(1);
        assertThat(b0.get("measuring_mode").asText()).isEqualTo("04");
        assertThat(rangeValues(b0)).contains(0x205F); // 8287 mm needs 14 distance bits
    }

    @Test
    void anExplicitModeWins() throws Exception {
        Path f = capture(v("real_lms_f4_config"), v("real_lms_b0_361_mm"));
        run("decode", "--mode", "00", f.toString());
        JsonNode b0 = lines().get(1);
        assertThat(b0.get("measuring_mode").asText()).isEqualTo("00");
        assertThat(rangeValues(b0)).doesNotContain(0x205F);
    }

    private static List<Integer> rangeValues(JsonNode b0) {
        List<Integer> r = new ArrayList<>();
        b0.get("ranges_mm").forEach(n -> {
            if (!n.isNull()) {
                r.add(n.asInt());
            }
        });
        return r;
    }

    @Test
    void decodesStatusAndConfigurationFields() throws Exception {
        Path f = capture(v("real_lms_b1_status"), v("real_lms_f7_config_accepted"), 
                v("lms_bb_01_variant_180_050_ok"));
        run("decode", f.toString());
        List<JsonNode> l = lines();
        JsonNode b1 = l.get(0);
        assertThat(b1.get("reply").asText()).isEqualTo("B1");
        assertThat(b1.get("baud").asInt()).isEqualTo(38400);
        assertThat(b1.get("serial").asText()).isEqualTo("05270497");
        assertThat(b1.get("angle_deg").asInt()).isEqualTo(180);
        assertThat(b1.get("resolution_deg").asDouble()).isEqualTo(0.5);
        JsonNode f7 = l.get(1);
        assertThat(f7.get("accepted").asBoolean()).isTrue();
        assertThat(f7.get("unit").asText()).isEqualTo("mm");
        assertThat(l.get(2).get("accepted").asBoolean()).isTrue();
    }

    @Test
    void readsStandardInputForADash() throws Exception {
        InputStream saved = System.in;
        try {
            System.setIn(new ByteArrayInputStream(v("lms_92_command_not_allowed")));
            assertThat(run("decode", "-")).isZero();
        } finally {
            System.setIn(saved);
        }
        assertThat(lines().get(0).get("reply").asText()).isEqualTo("92");
    }

    @Test
    void readsHexText() throws Exception {
        Path f = dir.resolve("capture.txt");
        Files.writeString(f, "# reply to 20 25\n06\n02 80 03 00 A0 00 10 16 0A  # A0\n0x02, 0x80\n");
        assertThat(run("decode", "--hex", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.get(0).get("reply").asText()).isEqualTo("A0");
        assertThat(l.get(1).get("summary").get("junk_bytes").asInt()).isEqualTo(2);
    }

    @Test
    void reportsABadHexTokenWithItsLine() throws Exception {
        Path f = dir.resolve("capture.txt");
        Files.writeString(f, "02 80\n03 0G\n");
        assertThat(run("decode", "--hex", f.toString())).isEqualTo(1);
        assertThat(err.toString()).contains("line 2").contains("0G");
    }

    @Test
    void printsParserEventsOnRequest() throws Exception {
        Path f = capture(Lms200Vectors.hex("06 55 15"));
        run("decode", "--events", f.toString());
        List<String> kinds = lines().stream().filter(n -> n.has("event")).map(n -> n.get("event").asText()).toList();
        assertThat(kinds).containsExactly("ack", "junk", "nak");
    }

    @Test
    void aMissingFileIsAClearError() {
        assertThat(run("decode", dir.resolve("nope.bin").toString())).isEqualTo(1);
        assertThat(err.toString()).contains("no such file").contains("nope.bin");
    }

    @Test
    void anUnknownModeIsAClearError() throws Exception {
        Path f = capture(v("real_lms_a0_00"));
        assertThat(run("decode", "--mode", "07", f.toString())).isEqualTo(2);
        assertThat(err.toString()).contains("--mode 07");
    }

    @Test
    void hexTextParserAcceptsCommasAndPrefixes() {
        assertThat(Lms200DecodeCommand.parseHexText("0x02,0X80 03\n# x\n00")).containsExactly(2, 0x80, 3, 0);
        assertThat(new String(Lms200DecodeCommand.parseHexText(""), StandardCharsets.US_ASCII)).isEmpty();
    }
}
