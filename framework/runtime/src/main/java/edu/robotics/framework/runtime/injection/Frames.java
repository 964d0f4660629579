package edu.robotics.framework.runtime.injection;

import java.io.IOException;
import java.io.InputStream;
import java.io.OutputStream;
import java.net.Socket;
import java.net.SocketTimeoutException;

/**
 * The framing of the injection protocol: every header travels as a 4-byte big-endian length
 * followed by that many bytes of {@link Header} text; an upload travels as exactly the number of
 * raw bytes its header announced. Reads run against a deadline for the whole frame, not per byte,
 * so a peer that trickles one byte at a time cannot hold a connection open past it.
 */
public final class Frames {
    /** The largest request header a server reads, bytes: requests are small, and this bounds what a stranger can send. */
    public static final int MAX_REQUEST_HEADER_BYTES = 64 * 1024;
    /** The largest reply header a client reads, bytes (a module list of a big system). */
    public static final int MAX_REPLY_HEADER_BYTES = 1024 * 1024;

    private Frames() {
    }

    /** Writes one header frame and flushes. */
    public static void write(OutputStream out, Header header) throws IOException {
        byte[] body = header.encode();
        if (body.length == 0 || body.length > MAX_REPLY_HEADER_BYTES) {
            throw new IllegalArgumentException("a header must be 1.." + MAX_REPLY_HEADER_BYTES + " bytes, not " + body.length);
        }
        int n = body.length;
        out.write(new byte[] {(byte) (n >>> 24), (byte) (n >>> 16), (byte) (n >>> 8), (byte) n});
        out.write(body);
        out.flush();
    }

    /** Reads frames and uploads from a socket against deadlines ({@link System#nanoTime()}: socket time is real time). */
    public static final class Reader {
        private final Socket socket;
        private final InputStream in;
        private final int maxHeaderBytes;

        /** @param maxHeaderBytes a longer frame is refused with {@link ErrorCode#BAD_FRAME} before it is read */
        public Reader(Socket socket, int maxHeaderBytes) throws IOException {
            this.socket = socket;
            this.in = socket.getInputStream();
            this.maxHeaderBytes = maxHeaderBytes;
        }

        /**
         * Reads one header frame that must be complete by {@code deadlineNanos}.
         *
         * @return the header, or null if the peer closed the connection cleanly before its first byte
         */
        public Header header(long deadlineNanos) throws ProtocolException, IOException {
            byte[] prefix = new byte[4];
            int got = read(prefix, deadlineNanos, "a header");
            if (got == 0) {
                return null;
            }
            if (got < 4) {
                throw new ProtocolException(ErrorCode.TRUNCATED, "the connection ended inside a frame's length");
            }
            long n = ((prefix[0] & 0xFFL) << 24) | ((prefix[1] & 0xFFL) << 16) | ((prefix[2] & 0xFFL) << 8) | (prefix[3] & 0xFFL);
            if (n == 0 || n > maxHeaderBytes) {
                throw new ProtocolException(ErrorCode.BAD_FRAME, "frame length " + n + " is outside 1.." + maxHeaderBytes
                        + ": this does not look like the injection protocol (4-byte big-endian length, then key=value lines)");
            }
            byte[] text = new byte[(int) n];
            if (read(text, deadlineNanos, "a header") < n) {
                throw new ProtocolException(ErrorCode.TRUNCATED, "the connection ended inside a header (" + n + " bytes announced)");
            }
            return Header.decode(text);
        }

        /** Reads exactly {@code length} upload bytes by {@code deadlineNanos}. */
        public byte[] upload(int length, long deadlineNanos) throws ProtocolException, IOException {
            byte[] b = new byte[length];
            int got = read(b, deadlineNanos, "the upload");
            if (got < length) {
                throw new ProtocolException(ErrorCode.TRUNCATED, "the connection ended after " + got + " of the "
                        + length + " announced upload bytes");
            }
            return b;
        }

        /** Fills {@code b}, returning fewer bytes only at end of stream. */
        private int read(byte[] b, long deadlineNanos, String what) throws ProtocolException, IOException {
            int off = 0;
            while (off < b.length) {
                long left = deadlineNanos - System.nanoTime();
                if (left <= 0) {
                    throw timeout(what, off);
                }
                socket.setSoTimeout((int) Math.max(1, Math.min(Integer.MAX_VALUE, (left + 999_999) / 1_000_000)));
                int n;
                try {
                    n = in.read(b, off, b.length - off);
                } catch (SocketTimeoutException e) {
                    throw timeout(what, off);
                }
                if (n < 0) {
                    return off;
                }
                off += n;
            }
            return off;
        }

        private static ProtocolException timeout(String what, int got) {
            return new ProtocolException(ErrorCode.TIMEOUT, what + " did not arrive in time (" + got
                    + " bytes received before the deadline)");
        }
    }
}
