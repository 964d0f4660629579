package edu.robotics.framework.runtime.loading;

import java.io.IOException;
import java.io.InputStream;
import java.nio.file.Path;
import java.util.Enumeration;
import java.util.zip.ZipEntry;
import java.util.zip.ZipException;
import java.util.zip.ZipFile;

/**
 * Bounds on what a plugin jar may unpack to, checked before a class loader reads it, so a zip bomb (a
 * small jar whose entries inflate to gigabytes) is refused instead of filling the heap: at most
 * {@link #MAX_ENTRIES} entries, each at most {@link #MAX_ENTRY_BYTES} and all together at most
 * {@link #MAX_TOTAL_BYTES} uncompressed. Every entry is inflated into one small buffer and its bytes
 * counted as they come: the sizes a zip's headers claim are never trusted, and an entry whose real
 * size differs from its directory entry is refused too (the class loader sizes its buffer from that
 * entry). Messages name the jar as the caller names it, never by a server-side path.
 */
public final class JarLimits {
    /** Entries a plugin jar may hold (the most a zip without zip64 extensions can). */
    public static final int MAX_ENTRIES = 65_535;
    /** Uncompressed bytes one entry may unpack to. */
    public static final long MAX_ENTRY_BYTES = 64L << 20;
    /** Uncompressed bytes a whole jar may unpack to. */
    public static final long MAX_TOTAL_BYTES = 512L << 20;
    /** The bounds every plugin jar is held to. */
    static final JarLimits DEFAULT = new JarLimits(MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_TOTAL_BYTES);

    private final int maxEntries;
    private final long maxEntryBytes;
    private final long maxTotalBytes;

    /** Other bounds: for tests, which need not unpack half a gigabyte to reach them. */
    JarLimits(int maxEntries, long maxEntryBytes, long maxTotalBytes) {
        this.maxEntries = maxEntries;
        this.maxEntryBytes = maxEntryBytes;
        this.maxTotalBytes = maxTotalBytes;
    }

    /**
     * Inflates every entry of {@code jar} and checks the {@linkplain #DEFAULT bounds}.
     *
     * @param name how to name the jar in messages ({@code plugins/lidar.jar}, {@code the uploaded jar})
     * @throws IOException saying which bound the jar breaks, or that it is no readable zip
     */
    public static void check(Path jar, String name) throws IOException {
        DEFAULT.inspect(jar, name);
    }

    /** Inflates every entry of {@code jar} and checks these bounds. */
    void inspect(Path jar, String name) throws IOException {
        try (ZipFile zip = new ZipFile(jar.toFile())) {
            if (zip.size() > maxEntries) {
                throw new IOException(name + " has " + zip.size() + " entries; a plugin jar may have at most "
                        + maxEntries);
            }
            byte[] buffer = new byte[64 * 1024];
            long total = 0;
            int entries = 0;
            Enumeration<? extends ZipEntry> all = zip.entries();
            while (all.hasMoreElements()) {
                ZipEntry e = all.nextElement();
                if (++entries > maxEntries) {
                    throw new IOException(name + " has more than " + MAX_ENTRIES + " entries");
                }
                if (e.getSize() > MAX_ENTRY_BYTES) {
                    throw tooLarge(name, e);
                }
                long size = 0;
                try (InputStream in = zip.getInputStream(e)) {
                    for (int n; (n = in.read(buffer)) > 0; ) {
                        size += n;
                        total += n;
                        if (size > maxEntryBytes) {
                            throw tooLarge(name, e);
                        }
                        if (total > maxTotalBytes) {
                            throw new IOException(name + " unpacks to more than " + mib(maxTotalBytes) + " in all; a"
                                    + " plugin jar may unpack to at most that (is it a zip bomb?)");
                        }
                    }
                }
                if (e.getSize() >= 0 && e.getSize() != size) {
                    throw new IOException(name + ": entry " + shortName(e) + " unpacks to " + size + " bytes, but the"
                            + " jar's directory says " + e.getSize() + ": the jar is damaged or forged");
                }
            }
        } catch (ZipException e) {
            throw new IOException(name + " is not a jar (zip) file: " + e.getMessage(), e);
        }
    }

    private IOException tooLarge(String name, ZipEntry e) {
        return new IOException(name + ": entry " + shortName(e) + " unpacks to more than " + mib(maxEntryBytes)
                + "; a plugin jar's entries may unpack to at most that (is it a zip bomb?)");
    }

    private static String mib(long bytes) {
        return bytes % (1 << 20) == 0 ? (bytes >> 20) + " MiB" : bytes + " bytes";
    }

    /** The entry's name, cut short: it comes from the jar, and may be long or hold anything. */
    private static String shortName(ZipEntry e) {
        String n = e.getName();
        StringBuilder sb = new StringBuilder();
        for (int i = 0; i < n.length() && sb.length() < 120; i++) {
            char c = n.charAt(i);
            sb.append(Character.isISOControl(c) ? '?' : c);
        }
        return sb.length() < n.length() ? sb + "..." : sb.toString();
    }
}
