package edu.robotics.bench.devices;

import com.sun.jna.Library;
import com.sun.jna.Memory;
import com.sun.jna.Native;
import com.sun.jna.NativeLong;
import com.sun.jna.Pointer;
import java.io.IOException;
import java.util.concurrent.locks.LockSupport;

/**
 * A device on a Linux pseudo-terminal, held in this process: this end is the pty's master, the
 * driver opens the slave ({@code /dev/pts/N}) through jSerialComm exactly as it opens a USB serial
 * adapter (the slave's line settings, raw 8N1, are the driver's). Java has no pty API, so the
 * master is opened with the C library's {@code posix_openpt} through JNA; this keeps the fake device
 * in the benchmark's process, so both ends of a latency are read from one {@code System.nanoTime}
 * and no relay process (socat, the Python emulator) adds its own hop.
 */
public final class PtyDeviceEnd implements DeviceEnd {
    private static final int O_RDWR = 2;
    private static final int O_NOCTTY = 0400;
    private static final short POLLIN = 1;
    private static final short POLLHUP = 0x10;

    /** The C library calls used (glibc and musl alike). */
    interface LibC extends Library {
        int posix_openpt(int flags);

        int grantpt(int fd);

        int unlockpt(int fd);

        String ptsname(int fd);

        NativeLong read(int fd, byte[] buffer, NativeLong count);

        NativeLong write(int fd, Pointer buffer, NativeLong count);

        int poll(Pointer fds, NativeLong nfds, int timeoutMs);

        int close(int fd);
    }

    private static volatile LibC libc;

    private final int master;
    private final String slave;
    private final Memory pollFd = new Memory(8);
    private volatile boolean closed;

    /** Opens a new pty pair. */
    public PtyDeviceEnd() throws IOException {
        LibC c = libc();
        int fd = c.posix_openpt(O_RDWR | O_NOCTTY);
        if (fd < 0) {
            throw new IOException("posix_openpt failed (errno " + Native.getLastError() + ")");
        }
        if (c.grantpt(fd) != 0 || c.unlockpt(fd) != 0) {
            c.close(fd);
            throw new IOException("grantpt/unlockpt failed (errno " + Native.getLastError() + ")");
        }
        String name = c.ptsname(fd);
        if (name == null) {
            c.close(fd);
            throw new IOException("ptsname failed (errno " + Native.getLastError() + ")");
        }
        master = fd;
        slave = name;
    }

    /** Whether this system can make ptys here (Linux with /dev/ptmx and a loadable C library). */
    public static String unavailableReason() {
        if (!System.getProperty("os.name", "").toLowerCase(java.util.Locale.ROOT).contains("linux")) {
            return "pseudo-terminals are measured on Linux only";
        }
        if (!new java.io.File("/dev/ptmx").exists()) {
            return "no /dev/ptmx on this system";
        }
        try {
            libc();
            return null;
        } catch (UnsatisfiedLinkError | NoClassDefFoundError e) {
            return "JNA cannot load the C library: " + e.getMessage();
        }
    }

    private static LibC libc() {
        LibC c = libc;
        if (c == null) {
            c = Native.load("c", LibC.class);
            libc = c;
        }
        return c;
    }

    @Override
    public String endpoint() {
        return slave;
    }

    @Override
    public int read(byte[] buffer, int timeoutMs) throws IOException {
        if (closed) {
            throw new IOException(slave + " is closed");
        }
        pollFd.setInt(0, master);
        pollFd.setShort(4, POLLIN);
        pollFd.setShort(6, (short) 0);
        int ready = libc.poll(pollFd, new NativeLong(1), Math.max(1, timeoutMs));
        if (ready <= 0) {
            return 0;
        }
        short revents = pollFd.getShort(6);
        if ((revents & POLLIN) == 0) {
            if ((revents & POLLHUP) != 0) {
                // nobody has the slave open (yet, or any more): the poll returns at once, so wait here
                LockSupport.parkNanos(Math.max(1, timeoutMs) * 1_000_000L);
            }
            return 0;
        }
        long n = libc.read(master, buffer, new NativeLong(buffer.length)).longValue();
        return n < 0 ? 0 : (int) n; // EIO: the slave was just closed
    }

    @Override
    public void write(byte[] data) throws IOException {
        Memory m = new Memory(data.length);
        m.write(0, data, 0, data.length);
        long done = 0;
        while (done < data.length) {
            long n = libc.write(master, m.share(done), new NativeLong(data.length - done)).longValue();
            if (n < 0) {
                throw new IOException("write to the pty master of " + slave + " failed (errno "
                        + Native.getLastError() + ")");
            }
            done += n;
        }
    }

    @Override
    public boolean connected() {
        return true;
    }

    @Override
    public void close() {
        if (!closed) {
            closed = true;
            libc.close(master);
        }
    }
}
