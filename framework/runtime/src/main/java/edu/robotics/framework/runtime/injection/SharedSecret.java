package edu.robotics.framework.runtime.injection;

import java.io.IOException;
import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.nio.file.FileSystems;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.attribute.PosixFilePermission;
import java.nio.file.attribute.PosixFilePermissions;
import java.security.MessageDigest;
import java.security.NoSuchAlgorithmException;
import java.util.Optional;
import java.util.Set;

/**
 * The token clients of the injection server must present, read from a file. Only its SHA-256
 * digest is kept, and tokens are compared digest to digest with {@link MessageDigest#isEqual}, so
 * the comparison takes the same time whatever the presented token is, its length included.
 */
public final class SharedSecret {
    /** A token file larger than this is refused: it is not a token. */
    public static final int MAX_TOKEN_BYTES = 4096;
    /** Tokens shorter than this draw a warning: they can be guessed. */
    public static final int RECOMMENDED_MIN_CHARS = 16;

    private final byte[] digest;
    private final int length;

    private SharedSecret(String token) {
        this.digest = sha256(token);
        this.length = token.length();
    }

    /** A secret from its text (tests, and the client holding what it read). */
    public static SharedSecret of(String token) {
        if (token.isEmpty()) {
            throw new IllegalArgumentException("an empty token is no secret");
        }
        return new SharedSecret(token);
    }

    /**
     * Reads a token file: UTF-8 text, surrounding blanks and line ends stripped.
     *
     * @throws IOException saying what is wrong (the caller names the file): unreadable, too big, not text, or empty
     */
    public static String readToken(Path file) throws IOException {
        if (!Files.isRegularFile(file)) {
            throw new IOException(Files.exists(file) ? "not a regular file" : "the file does not exist");
        }
        long size = Files.size(file);
        if (size > MAX_TOKEN_BYTES) {
            throw new IOException("the file is " + size + " bytes: a token file holds one token of at most "
                    + MAX_TOKEN_BYTES + " bytes");
        }
        byte[] bytes;
        try {
            bytes = Files.readAllBytes(file);
        } catch (java.nio.file.AccessDeniedException e) {
            throw new IOException("permission denied: this user cannot read the file", e);
        } catch (IOException e) {
            throw new IOException("cannot read the file: " + e, e);
        }
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new IOException("the file is not UTF-8 text");
        }
        String token = text.strip();
        if (token.isEmpty()) {
            throw new IOException("the file is empty: an empty token is refused (put a long random string in it,"
                    + " e.g. head -c 32 /dev/urandom | base64 > " + file + ")");
        }
        return token;
    }

    /**
     * Why the file is too open, if it is readable by group or others (POSIX file systems only), e.g.
     * {@code "rw-r--r--"}; empty when it is private or permissions cannot be told.
     */
    public static Optional<String> tooOpen(Path file) {
        if (!FileSystems.getDefault().supportedFileAttributeViews().contains("posix")) {
            return Optional.empty();
        }
        try {
            Set<PosixFilePermission> p = Files.getPosixFilePermissions(file);
            if (p.contains(PosixFilePermission.GROUP_READ) || p.contains(PosixFilePermission.OTHERS_READ)) {
                return Optional.of(PosixFilePermissions.toString(p));
            }
        } catch (IOException | UnsupportedOperationException e) {
            return Optional.empty();
        }
        return Optional.empty();
    }

    /** Whether {@code presented} is the token, in time independent of its content and length. */
    public boolean matches(String presented) {
        return MessageDigest.isEqual(digest, sha256(presented));
    }

    /** Number of characters of the token (for the weak-token warning; says nothing about its content). */
    public int length() {
        return length;
    }

    private static byte[] sha256(String s) {
        try {
            return MessageDigest.getInstance("SHA-256").digest(s.getBytes(StandardCharsets.UTF_8));
        } catch (NoSuchAlgorithmException e) {
            throw new IllegalStateException("every Java platform has SHA-256", e);
        }
    }

    @Override
    public String toString() {
        return "SharedSecret[hidden]";
    }
}
