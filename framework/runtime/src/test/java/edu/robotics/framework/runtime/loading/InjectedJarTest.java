package edu.robotics.framework.runtime.loading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.runtime.ModuleChangeException;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.fixtures.ZipBombs;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Uploaded jars that are refused leave nothing behind and tell the client nothing about the server's files. */
class InjectedJarTest {
    @TempDir
    Path uploads;

    private final ApiOnlyClassLoader api = new ApiOnlyClassLoader(InjectedJarTest.class.getClassLoader());

    private String refusal(byte[] jar, String className) {
        Throwable t = org.assertj.core.api.Assertions.catchThrowable(() -> InjectedJar.load(jar, className,
                ModuleType.SENSOR, null, "injected from 10.0.0.5:40012", api, uploads));
        assertThat(t).isInstanceOf(ModuleChangeException.class);
        return t.getMessage();
    }

    private long filesLeft() throws IOException {
        try (Stream<Path> s = Files.list(uploads)) {
            return s.count();
        }
    }

    @Test
    void aZipBombIsRefusedWithoutUnpackingItAndDeleted() throws IOException {
        String m = refusal(Files.readAllBytes(ZipBombs.gigabyteClass()), "injected.Big");
        assertThat(m).isEqualTo("the upload is not a usable jar: the jar uploaded for injected.Big (injected from"
                + " 10.0.0.5:40012): entry injected/Big.class unpacks to more than 64 MiB; a plugin jar's entries may"
                + " unpack to at most that (is it a zip bomb?)");
        assertThat(filesLeft()).as("the refused upload is deleted").isZero();
    }

    @Test
    void aRefusalNamesNoPathOnTheServer() throws IOException {
        String m = refusal(new byte[] {'P', 'K', 3, 4, 0, 0}, "injected.Tick");
        assertThat(m).contains("not a jar (zip) file").doesNotContain(uploads.toString())
                .doesNotContain(System.getProperty("java.io.tmpdir")).doesNotContain("injected-");
        assertThat(filesLeft()).isZero();
    }

    @Test
    void aClassThatIsNotInTheJarIsRefusedAndTheUploadDeleted() throws IOException {
        Path jar = ZipBombs.zeros(uploads.resolveSibling(uploads.getFileName() + "-src").resolve("ok.jar"),
                "data/x.bin", 10);
        String m = refusal(Files.readAllBytes(jar), "injected.Missing");
        assertThat(m).startsWith("the jar has no class injected.Missing");
        assertThat(filesLeft()).isZero();
    }

    @Test
    void aMalformedClassNameIsRefusedBeforeAnythingIsStored() throws IOException {
        assertThatThrownBy(() -> InjectedJar.load(new byte[10], "../etc/passwd", ModuleType.SENSOR, null, "x", api,
                uploads)).hasMessageContaining("is not a Java class name");
        assertThat(filesLeft()).isZero();
    }
}
