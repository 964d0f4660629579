package edu.robotics.framework.runtime.loading;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.runtime.fixtures.ZipBombs;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Zip bombs are refused while their entries are inflated and counted, before anything reads them whole. */
class JarLimitsTest {
    @TempDir
    static Path dir;
    private static Path gigabyteClass;

    @BeforeAll
    static void build() throws IOException {
        gigabyteClass = ZipBombs.gigabyteClass();
    }

    @Test
    void aClassEntryThatUnpacksToAGigabyteIsRefusedNamingTheEntry() throws IOException {
        assertThat(Files.size(gigabyteClass)).as("the bomb is small").isLessThan(8L << 20);
        assertThatThrownBy(() -> JarLimits.check(gigabyteClass, "plugins/bomb.jar"))
                .isInstanceOf(IOException.class)
                .hasMessage("plugins/bomb.jar: entry injected/Big.class unpacks to more than 64 MiB; a plugin jar's"
                        + " entries may unpack to at most that (is it a zip bomb?)");
    }

    @Test
    void aGigabyteEntryWhoseDirectoryClaimsAKilobyteIsRefusedByCountingWhatItInflatesTo() throws IOException {
        Path liar = ZipBombs.claimSize(Files.copy(gigabyteClass, dir.resolve("liar.jar")), "injected/Big.class", 1000);
        try (java.util.zip.ZipFile z = new java.util.zip.ZipFile(liar.toFile())) {
            assertThat(z.getEntry("injected/Big.class").getSize()).as("what the header says").isEqualTo(1000);
        }
        assertThatThrownBy(() -> JarLimits.check(liar, "liar.jar"))
                .hasMessageStartingWith("liar.jar: entry injected/Big.class unpacks to more than 64 MiB");
    }

    @Test
    void anEntryThatUnpacksToOtherThanItsDirectorySaysIsRefused() throws IOException {
        Path jar = ZipBombs.claimSize(ZipBombs.zeros(dir.resolve("short.jar"), "a/B.class", 5000), "a/B.class", 100);
        assertThatThrownBy(() -> JarLimits.check(jar, "short.jar")).hasMessage("short.jar: entry a/B.class unpacks to"
                + " 5000 bytes, but the jar's directory says 100: the jar is damaged or forged");
    }

    @Test
    void entriesEachWithinTheBoundButTooMuchInAllAreRefused() throws IOException {
        Path jar = ZipBombs.zeros(dir.resolve("parts.jar"), new String[] {"data/a", "data/b", "data/c"}, 3 << 20);
        JarLimits small = new JarLimits(100, 4 << 20, 8 << 20);
        assertThatThrownBy(() -> small.inspect(jar, "parts.jar")).hasMessageStartingWith(
                "parts.jar unpacks to more than 8 MiB in all");
    }

    @Test
    void moreEntriesThanTheBoundAreRefused() throws IOException {
        Path jar = ZipBombs.manyEntries(dir.resolve("many.jar"), 101);
        JarLimits small = new JarLimits(100, 4 << 20, 8 << 20);
        assertThatThrownBy(() -> small.inspect(jar, "many.jar")).hasMessageContaining("at most 100");
    }

    @Test
    void aJarWithinTheBoundsPasses() throws IOException {
        Path jar = ZipBombs.zeros(dir.resolve("ok.jar"), "data/table.bin", 1 << 20);
        JarLimits.check(jar, "ok.jar");
    }

    @Test
    void aFileThatIsNoZipIsSaidToBeNone() throws IOException {
        Path f = Files.writeString(dir.resolve("text.jar"), "not a zip");
        assertThatThrownBy(() -> JarLimits.check(f, "text.jar")).hasMessageStartingWith("text.jar is not a jar (zip) file");
    }
}
