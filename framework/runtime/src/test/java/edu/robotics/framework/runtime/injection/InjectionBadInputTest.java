package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.ApiVersion;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import java.util.Random;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * A corpus of bad requests against one live server: each gets a clear refusal, nothing is loaded,
 * the running system is undisturbed (same modules, counter still advancing without a gap) and the
 * server keeps serving: after every case a valid client lists, injects and removes a module.
 */
class InjectionBadInputTest {
    private static final int MAX_UPLOAD = 100_000;

    @TempDir
    static Path dir;
    private static LiveSystem live;
    private static List<String> baseline;

    @BeforeAll
    static void start() throws Exception {
        live = LiveSystem.start(dir, "injection.max_upload_bytes=" + MAX_UPLOAD);
        baseline = live.moduleNames();
    }

    @AfterAll
    static void stop() {
        live.close();
    }

    @AfterEach
    void theSystemIsUndisturbedAndTheServerKeepsServing() throws Exception {
        assertThat(live.moduleNames()).as("nothing was loaded").isEqualTo(baseline);
        live.awaitCounterAdvances(10);
        live.assertCounterGaplessAndNeverRestarted();
        try (InjectionClient c = live.client()) {
            assertThat(c.list()).hasSize(baseline.size());
            c.inject("IAdviser", "injected.CountingAdviser", null, Map.of(), ModuleJars.countingAdviser());
            c.remove("CountingAdviser");
        }
        assertThat(live.moduleNames()).isEqualTo(baseline);
    }

    private static Header inject(String type, String className, int bytes, String... params) {
        Header.Builder b = Header.builder().add("op", "inject").add("type", type).add("class", className);
        for (String p : params) {
            b.add("param", p);
        }
        return b.add("jar_bytes", bytes).build();
    }

    /** Sends an inject request and its upload; returns the client for the final reply. */
    private static RawClient upload(String type, String className, byte[] jar, String... params) throws Exception {
        RawClient c = RawClient.authenticated(live.address());
        c.send(inject(type, className, jar.length, params));
        assertThat(c.reply().first("status")).contains("CONTINUE");
        c.send(jar);
        return c;
    }

    // ---- authentication --------------------------------------------------------------------------------

    @Test
    void aRequestBeforeHelloIsUnauthorizedAndClosed() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "list").build());
            c.expectError(ErrorCode.UNAUTHORIZED, "authenticate first");
            c.expectClosed();
        }
    }

    @Test
    void helloWithoutATokenIsUnauthorizedAndClosed() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "hello").add("protocol", "1").build());
            c.expectError(ErrorCode.UNAUTHORIZED, "no token");
            c.expectClosed();
        }
    }

    @Test
    void aWrongTokenIsUnauthorizedAndClosed() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "hello").add("protocol", "1").add("token", LiveSystem.TOKEN + "x").build());
            c.expectError(ErrorCode.UNAUTHORIZED, "wrong token");
            c.expectClosed();
        }
    }

    @Test
    void aWrongTokenOfTheRightLengthIsUnauthorizedAndClosed() throws Exception {
        String wrong = LiveSystem.TOKEN.substring(0, LiveSystem.TOKEN.length() - 1)
                + (LiveSystem.TOKEN.endsWith("f") ? "e" : "f");
        assertThat(wrong).hasSameSizeAs(LiveSystem.TOKEN).isNotEqualTo(LiveSystem.TOKEN);
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "hello").add("protocol", "1").add("token", wrong).build());
            c.expectError(ErrorCode.UNAUTHORIZED, "wrong token");
            c.expectClosed();
        }
    }

    @Test
    void anotherProtocolVersionIsRefused() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(Header.builder().add("op", "hello").add("protocol", "2").add("token", LiveSystem.TOKEN).build());
            c.expectError(ErrorCode.UNSUPPORTED_PROTOCOL, "speaks protocol 1, not 2");
            c.expectClosed();
        }
    }

    // ---- framing ---------------------------------------------------------------------------------------

    @Test
    void garbageBytesAreABadFrameAndClosed() throws Exception {
        byte[] garbage = new byte[512];
        new Random(8).nextBytes(garbage);
        garbage[0] = (byte) 0xFF;
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(garbage);
            c.expectError(ErrorCode.BAD_FRAME, "does not look like the injection protocol");
            c.expectClosed();
        }
    }

    @Test
    void anHttpRequestIsABadFrame() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send("GET / HTTP/1.1\r\nHost: robot\r\n\r\n".getBytes(StandardCharsets.US_ASCII));
            c.expectError(ErrorCode.BAD_FRAME, "frame length");
            c.expectClosed();
        }
    }

    @Test
    void aHeaderOverTheRequestLimitIsRefusedBeforeItIsRead() throws Exception {
        int n = Frames.MAX_REQUEST_HEADER_BYTES + 1;
        try (RawClient c = RawClient.connect(live.address())) {
            // the length alone: the refusal cannot have waited for the announced bytes
            c.send(new byte[] {(byte) (n >>> 24), (byte) (n >>> 16), (byte) (n >>> 8), (byte) n});
            c.expectError(ErrorCode.BAD_FRAME, "frame length " + n + " is outside 1.." + Frames.MAX_REQUEST_HEADER_BYTES);
            c.expectClosed();
        }
    }

    @Test
    void aFrameThatIsNotKeyValueTextIsABadHeader() throws Exception {
        try (RawClient c = RawClient.connect(live.address())) {
            c.send(new byte[] {0, 0, 0, 6, (byte) 0xC3, 0x28, 'x', '=', 'y', '\n'});
            c.expectError(ErrorCode.BAD_HEADER, "not UTF-8");
            c.expectClosed();
        }
    }

    // ---- uploads ---------------------------------------------------------------------------------------

    @Test
    void aTruncatedUploadIsRefusedAndLoadsNothing() throws Exception {
        byte[] jar = ModuleJars.tickSensor("v1");
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(inject("ISensor", "injected.TickSensor", jar.length));
            assertThat(c.reply().first("status")).contains("CONTINUE");
            c.send(java.util.Arrays.copyOf(jar, jar.length / 2));
            c.socket.shutdownOutput();
            c.expectError(ErrorCode.TRUNCATED, "after " + jar.length / 2 + " of the " + jar.length);
            c.expectClosed();
        }
    }

    @Test
    void anOversizeUploadIsRefusedBeforeAnyOfItIsRead() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            // only the header is sent: the refusal cannot have waited for the body
            c.send(inject("ISensor", "injected.TickSensor", MAX_UPLOAD + 1));
            c.expectError(ErrorCode.TOO_LARGE, "at most " + MAX_UPLOAD + " (injection.max_upload_bytes)");
            // no body was sent, so the connection is still in step and serves the next request
            c.send(Header.builder().add("op", "list").build());
            assertThat(c.reply().first("status")).contains("OK");
        }
    }

    @Test
    void aNonJarIsRefused() throws Exception {
        byte[] notAJar = new byte[3000];
        new Random(3).nextBytes(notAJar);
        try (RawClient c = upload("ISensor", "injected.TickSensor", notAJar)) {
            c.expectError(ErrorCode.REFUSED, "not a usable jar");
        }
    }

    @Test
    void aJarBuiltAgainstANewerApiIsRefusedNamingTheDeclaredAndSupportedVersions() throws Exception {
        String newer = ApiVersion.CURRENT.major() + "." + (ApiVersion.CURRENT.minor() + 1);
        try (RawClient c = upload("ISensor", "injected.TickSensor", ModuleJars.tickSensorDeclaring(newer))) {
            Header reply = c.expectError(ErrorCode.REFUSED, "is built against framework API " + newer
                    + " (Robot-Api-Version: " + newer + "), but this runtime supports API " + ApiVersion.CURRENT);
            assertThat(reply.first("message").orElseThrow())
                    .startsWith("the jar uploaded for injected.TickSensor (injected from 127.0.0.1:");
        }
    }

    @Test
    void aJarDeclaringAMalformedApiVersionIsRefused() throws Exception {
        try (RawClient c = upload("ISensor", "injected.TickSensor", ModuleJars.tickSensorDeclaring("latest"))) {
            c.expectError(ErrorCode.REFUSED, "Robot-Api-Version: 'latest' is not an API version");
        }
    }

    @Test
    void aClassThatIsNotInTheJarIsRefused() throws Exception {
        try (RawClient c = upload("ISensor", "injected.Missing", ModuleJars.tickSensor("v1"))) {
            c.expectError(ErrorCode.REFUSED, "the jar has no class injected.Missing (it has: injected.TickSensor)");
        }
    }

    @Test
    void aClassOfAnotherModuleTypeIsRefused() throws Exception {
        try (RawClient c = upload("IAdviser", "injected.TickSensor", ModuleJars.tickSensor("v1"))) {
            c.expectError(ErrorCode.REFUSED, "injected.TickSensor is an ISensor, not an IAdviser");
        }
    }

    @Test
    void aClassThatIsNoModuleIsRefused() throws Exception {
        try (RawClient c = upload("ISensor", "injected.Plain", ModuleJars.notAModule())) {
            c.expectError(ErrorCode.REFUSED, "injected.Plain is not a framework module");
        }
    }

    @Test
    void aModuleThatThrowsInConfigureIsRefusedWithItsMessage() throws Exception {
        try (RawClient c = upload("ISensor", "injected.ConfigureThrows", ModuleJars.failsToConfigure())) {
            c.expectError(ErrorCode.REFUSED, "failed to configure: no gizmo on /dev/ttyUSB7");
        }
    }

    @Test
    void aModuleThatThrowsInActivateIsRefusedWithItsMessage() throws Exception {
        try (RawClient c = upload("ISensor", "injected.ActivateThrows", ModuleJars.failsToActivate())) {
            c.expectError(ErrorCode.REFUSED, "failed to activate: gizmo did not answer");
        }
    }

    @Test
    void aReplacementThatFailsToConfigureLeavesTheOldOneRunning() throws Exception {
        byte[] jar = ModuleJars.failsToConfigure();
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "replace").add("name", "CountingSensor").add("type", "ISensor")
                    .add("class", "injected.ConfigureThrows").add("jar_bytes", jar.length).build());
            assertThat(c.reply().first("status")).contains("CONTINUE");
            c.send(jar);
            c.expectError(ErrorCode.REFUSED, "no gizmo on /dev/ttyUSB7");
        }
        assertThat(live.system.module("CountingSensor").orElseThrow().className())
                .isEqualTo(edu.robotics.framework.runtime.fixtures.CountingSensor.class.getName());
    }

    @Test
    void anUnknownParameterIsRefused() throws Exception {
        try (RawClient c = upload("ISensor", "injected.TickSensor", ModuleJars.tickSensor("v1"), "speed=3")) {
            c.expectError(ErrorCode.REFUSED, "unknown parameter TickSensor.speed");
        }
    }

    @Test
    void anOutOfRangeParameterIsRefused() throws Exception {
        try (RawClient c = upload("ISensor", "injected.TickSensor", ModuleJars.tickSensor("v1"), "rate_hz=5000")) {
            c.expectError(ErrorCode.REFUSED, "TickSensor.rate_hz=5000");
        }
    }

    // ---- refused before the upload ---------------------------------------------------------------------

    @Test
    void aSecondCollaborationSpaceIsRefusedBeforeTheUpload() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(inject("ICollaborationSpace", "edu.robotics.DCS", 2000));
            c.expectError(ErrorCode.REFUSED, "a system has exactly one ICollaborationSpace");
        }
    }

    @Test
    void aTakenNameIsRefusedBeforeTheUpload() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "inject").add("type", "ISensor").add("class", "x.CountingSensor")
                    .add("jar_bytes", 2000).build());
            c.expectError(ErrorCode.REFUSED, "a module named CountingSensor is already running");
        }
    }

    @Test
    void anUnknownModuleTypeIsABadRequestAndTheConnectionStaysUsable() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(inject("IGizmo", "x.Y", 2000));
            c.expectError(ErrorCode.BAD_REQUEST, "unknown module type 'IGizmo': expected ISensor or IAdviser");
            c.send(Header.builder().add("op", "list").build());
            assertThat(c.reply().first("status")).contains("OK");
        }
    }

    @Test
    void anUnknownOperationIsABadRequest() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "shell").build());
            c.expectError(ErrorCode.BAD_REQUEST, "unknown operation op=shell");
        }
    }

    @Test
    void aMisspelledFieldIsABadRequest() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "inject").add("type", "ISensor").add("clas", "x.Y")
                    .add("jar_bytes", 10).build());
            c.expectError(ErrorCode.BAD_REQUEST, "op=inject takes no field 'clas'");
        }
    }

    @Test
    void aMalformedClassNameIsABadRequest() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(inject("ISensor", "../../etc/passwd", 10));
            c.expectError(ErrorCode.BAD_REQUEST, "is not a Java class name");
        }
    }

    @Test
    void removingACoreModuleOrAnUnknownOneIsRefused() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "remove").add("name", "DCS").build());
            c.expectError(ErrorCode.REFUSED, "exactly one ICollaborationSpace");
            c.send(Header.builder().add("op", "remove").add("name", "Nope").build());
            c.expectError(ErrorCode.REFUSED, "no module named Nope");
        }
    }

    @Test
    void replacingAModuleByOneOfAnotherTypeIsRefusedBeforeTheUpload() throws Exception {
        try (RawClient c = RawClient.authenticated(live.address())) {
            c.send(Header.builder().add("op", "replace").add("name", "CountingSensor").add("type", "IAdviser")
                    .add("class", "x.Y").add("jar_bytes", 2000).build());
            c.expectError(ErrorCode.REFUSED, "CountingSensor is an ISensor; its replacement must be one too");
        }
    }
}
