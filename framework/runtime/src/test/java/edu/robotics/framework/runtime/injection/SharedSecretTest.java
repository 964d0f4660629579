package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import java.io.IOException;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermissions;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Reading and comparing the injection server's token. */
class SharedSecretTest {
    @TempDir
    Path dir;

    @Test
    void surroundingBlanksAndTheLineEndAreNotPartOfTheToken() throws Exception {
        Path f = Files.writeString(dir.resolve("t"), "  abc def\n\n");
        assertThat(SharedSecret.readToken(f)).isEqualTo("abc def");
    }

    @Test
    void anEmptyTokenFileIsRefused() throws Exception {
        Path f = Files.writeString(dir.resolve("t"), " \n\t\n");
        assertThatThrownBy(() -> SharedSecret.readToken(f)).isInstanceOf(IOException.class).hasMessageContaining("is empty");
    }

    @Test
    void aMissingTokenFileIsRefused() {
        Path f = dir.resolve("absent");
        assertThatThrownBy(() -> SharedSecret.readToken(f)).hasMessageContaining("does not exist");
    }

    @Test
    void aFileTooLargeForATokenIsRefused() throws Exception {
        Path f = Files.write(dir.resolve("t"), new byte[SharedSecret.MAX_TOKEN_BYTES + 1]);
        assertThatThrownBy(() -> SharedSecret.readToken(f)).hasMessageContaining("at most " + SharedSecret.MAX_TOKEN_BYTES);
    }

    @Test
    void aBinaryFileIsRefused() throws Exception {
        Path f = Files.write(dir.resolve("t"), new byte[] {(byte) 0xFF, (byte) 0xFE, 1});
        assertThatThrownBy(() -> SharedSecret.readToken(f)).hasMessageContaining("not UTF-8");
    }

    @Test
    void onlyTheExactTokenMatches() {
        SharedSecret s = SharedSecret.of("correct horse battery staple");
        assertThat(s.matches("correct horse battery staple")).isTrue();
        assertThat(s.matches("correct horse battery stapl")).isFalse();
        assertThat(s.matches("correct horse battery staple ")).isFalse();
        assertThat(s.matches("")).isFalse();
    }

    @Test
    void aWrongTokenOfTheRightLengthDoesNotMatch() {
        String token = "correct horse battery staple";
        SharedSecret s = SharedSecret.of(token);
        // a comparison of lengths, or of a prefix, would take each of these for the token
        assertThat(s.matches("correct horse battery staplf")).isFalse();
        assertThat(s.matches("Correct horse battery staple")).isFalse();
        assertThat(s.matches("x".repeat(token.length()))).isFalse();
        assertThat("correct horse battery staplf").hasSameSizeAs(token);
    }

    @Test
    void aFileReadableByOthersIsReportedAndAPrivateOneIsNot() throws Exception {
        assumeTrue(FileSystems.getDefault().supportedFileAttributeViews().contains("posix"),
                "file permissions are POSIX-only; this file system has none");
        Path open = Files.writeString(dir.resolve("open"), "x");
        Files.setPosixFilePermissions(open, PosixFilePermissions.fromString("rw-r--r--"));
        Path closed = Files.writeString(dir.resolve("closed"), "x");
        Files.setPosixFilePermissions(closed, PosixFilePermissions.fromString("rw-------"));
        assertThat(SharedSecret.tooOpen(open)).contains("rw-r--r--");
        assertThat(SharedSecret.tooOpen(closed)).isEmpty();
    }
}
