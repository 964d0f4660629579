package edu.robotics.app.arcos;

import static org.assertj.core.api.Assertions.assertThat;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import edu.robotics.arcos.ArcosFrame;
import edu.robotics.arcos.Command;
import edu.robotics.arcos.Commands;
import edu.robotics.arcos.EncoderPac;
import edu.robotics.arcos.FakeP3at;
import edu.robotics.arcos.RobotIdentity;
import edu.robotics.arcos.Sip;
import java.io.ByteArrayOutputStream;
import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import picocli.CommandLine;

class ArcosDecodeCommandTest {
    private static final ObjectMapper JSON = new ObjectMapper();

    @TempDir
    Path dir;

    private final StringWriter out = new StringWriter();
    private final StringWriter err = new StringWriter();

    private int run(String... args) {
        CommandLine cl = new CommandLine(new ArcosCommand());
        cl.setOut(new PrintWriter(out));
        cl.setErr(new PrintWriter(err));
        return cl.execute(args);
    }

    private List<JsonNode> lines() throws Exception {
        List<JsonNode> l = new ArrayList<>();
        for (String s : out.toString().split("\\R")) {
            if (!s.isBlank()) {
                l.add(JSON.readTree(s));
            }
        }
        return l;
    }

    private Path capture(byte[]... parts) throws Exception {
        ByteArrayOutputStream o = new ByteArrayOutputStream();
        for (byte[] p : parts) {
            o.writeBytes(p);
        }
        Path f = dir.resolve("capture.bin");
        Files.write(f, o.toByteArray());
        return f;
    }

    @Test
    void decodesARobotSideCaptureWithJunkAndACorruptPacket() throws Exception {
        Sip sip = Sip.builder().type(Sip.TYPE_MOVING).position(500, 20, -100).wheels(200, 210)
                .sonar(new int[] {3}, new int[] {1234}).rotVel(-30).build();
        byte[] corrupt = sip.encode();
        corrupt[7] ^= 0x10;
        byte[] junk = {0x01, 0x02, 0x03};
        Path f = capture(junk, new RobotIdentity("P3AT", "Pioneer", "p3at").encode(), sip.encode(), corrupt,
                new EncoderPac(100000, -5).encode(), ArcosFrame.build(0x77, new byte[] {9}));
        assertThat(run("decode", "--from", "robot", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l).hasSize(5);
        assertThat(l.get(0).get("type").asText()).isEqualTo("sync2_reply");
        assertThat(l.get(0).get("offset").asLong()).isEqualTo(3);
        assertThat(l.get(0).get("subclass").asText()).isEqualTo("p3at");
        JsonNode s = l.get(1);
        assertThat(s.get("type").asText()).isEqualTo("sip");
        assertThat(s.get("moving").asBoolean()).isTrue();
        assertThat(s.get("x").asInt()).isEqualTo(500);
        assertThat(s.get("th").asInt()).isEqualTo(-100);
        assertThat(s.get("rot_vel").asInt()).isEqualTo(-30);
        assertThat(s.get("sonar").get(0).get("disc").asInt()).isEqualTo(3);
        assertThat(s.get("sonar").get(0).get("range").asInt()).isEqualTo(1234);
        assertThat(l.get(2).get("type").asText()).isEqualTo("encoderpac");
        assertThat(l.get(2).get("left").asInt()).isEqualTo(100000);
        assertThat(l.get(3).get("type").asText()).isEqualTo("unknown");
        assertThat(l.get(3).get("id").asInt()).isEqualTo(0x77);
        JsonNode summary = l.get(4).get("summary");
        assertThat(summary.get("packets").asLong()).isEqualTo(4);
        assertThat(summary.get("bad_checksum").asLong()).isEqualTo(1);
        assertThat(summary.get("junk_bytes").asLong()).isEqualTo(junk.length + corrupt.length);
        assertThat(l.get(4).size()).isEqualTo(1);
        assertThat(summary.size()).isEqualTo(3);
    }

    @Test
    void decodesAClientSideCaptureAsCommands() throws Exception {
        Path f = capture(Commands.open(), Commands.velocity(-200), Commands.withString(Command.TTY2, "TEST"),
                Commands.stop());
        assertThat(run("decode", "--from", "client", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.get(0).get("command").asText()).isEqualTo("OPEN");
        assertThat(l.get(0).get("value").asInt()).isEqualTo(1);
        assertThat(l.get(1).get("command").asText()).isEqualTo("VEL");
        assertThat(l.get(1).get("value").asInt()).isEqualTo(-200);
        assertThat(l.get(2).get("arg").asText()).isEqualTo("string");
        assertThat(l.get(2).get("text").asText()).isEqualTo("TEST");
        assertThat(l.get(3).get("command").asText()).isEqualTo("STOP");
        assertThat(l.get(3).get("arg").asText()).isEqualTo("none");
        assertThat(l.get(4).get("summary").get("packets").asLong()).isEqualTo(4);
    }

    @Test
    void automaticDirectionTellsCommandsFromRobotPacketsSharingAnId() throws Exception {
        // 0x20 is both VEL2 (client) and the CONFIGpac (robot)
        FakeP3at robot = new FakeP3at();
        Path f = capture(Commands.wheelVelocities(-200, 200, 20), robot.config().encode(), Commands.sync(0));
        assertThat(run("decode", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.get(0).get("direction").asText()).isEqualTo("client");
        assertThat(l.get(0).get("command").asText()).isEqualTo("VEL2");
        assertThat(l.get(1).get("direction").asText()).isEqualTo("robot");
        assertThat(l.get(1).get("type").asText()).isEqualTo("configpac");
        assertThat(l.get(1).get("watchdog").asInt()).isEqualTo(2000);
        assertThat(l.get(2).get("direction").asText()).isEqualTo("either");
    }

    @Test
    void readsHexTextWithComments() throws Exception {
        Path f = dir.resolve("capture.txt");
        Files.writeString(f, "# a pulse\nFA FB 03 00 00 00\nFA FB 06 0B 3B C8 00 D3 3B  # VEL 200\n",
                StandardCharsets.US_ASCII);
        assertThat(run("decode", "--hex", "--from", "client", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.get(1).get("value").asInt()).isEqualTo(200);
        assertThat(l.get(2).get("summary").get("junk_bytes").asLong()).isZero();
    }

    @Test
    void aMissingFileIsAClearErrorWithExitCodeOne() {
        assertThat(run("decode", dir.resolve("nope.bin").toString())).isEqualTo(1);
        assertThat(err.toString()).contains("cannot read").contains("nope.bin");
    }

    @Test
    void badHexTextNamesTheLine() throws Exception {
        Path f = dir.resolve("bad.txt");
        Files.writeString(f, "FA FB\nFA ZZ\n");
        assertThat(run("decode", "--hex", f.toString())).isEqualTo(1);
        assertThat(err.toString()).contains("line 2").contains("ZZ");
    }

    @Test
    void anUnknownSideIsAUsageError() throws Exception {
        Path f = capture(Commands.stop());
        assertThat(run("decode", "--from", "both", f.toString())).isEqualTo(2);
        assertThat(err.toString()).contains("expected robot, client or auto");
    }

    @Test
    void aTruncatedLastPacketCountsAsJunk() throws Exception {
        byte[] vel = Commands.velocity(100);
        Path f = capture(Commands.stop(), java.util.Arrays.copyOf(vel, 5));
        assertThat(run("decode", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l.get(l.size() - 1).get("summary").get("junk_bytes").asLong()).isEqualTo(5);
    }

    @Test
    void anIntactPacketBehindATruncatedHeaderAtTheEndIsDecoded() throws Exception {
        Path f = dir.resolve("capture.txt");
        Files.writeString(f, "FA FB 20 FA FB 03 00 00 00\n", StandardCharsets.US_ASCII);
        assertThat(run("decode", "--hex", f.toString())).isZero();
        List<JsonNode> l = lines();
        assertThat(l).hasSize(2);
        assertThat(l.get(0).get("offset").asLong()).isEqualTo(3);
        assertThat(l.get(0).get("direction").asText()).isEqualTo("either"); // PULSE, or the robot's echo of SYNC0
        JsonNode summary = l.get(1).get("summary");
        assertThat(summary.get("packets").asLong()).isEqualTo(1);
        assertThat(summary.get("junk_bytes").asLong()).isEqualTo(3);
    }
}
