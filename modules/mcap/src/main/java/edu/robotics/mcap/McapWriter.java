package edu.robotics.mcap;

import static edu.robotics.mcap.McapFormat.*;

import java.io.BufferedOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;
import java.util.zip.CRC32;

/**
 * Writes an indexed MCAP file in one pass, without seeking:
 *
 * <pre>
 * Magic, Header, data section: Schema and Channel records (outside chunks, as registered), Attachment
 *   and Metadata records, and Chunks of messages, each followed by one MessageIndex per channel;
 * DataEnd (with the data-section CRC), summary: Schemas, Channels, Statistics, ChunkIndexes,
 *   AttachmentIndexes, MetadataIndexes (grouped by opcode), one SummaryOffset per group,
 * Footer (with the summary CRC), Magic.
 * </pre>
 *
 * Every chunk carries its uncompressed CRC and every attachment its CRC. A chunk is closed when its
 * uncompressed records reach {@link Options#chunkSize()}, on {@link #flush()} and on {@link #close()}.
 *
 * <p>Usage:
 * <pre>{@code
 * try (McapWriter w = McapWriter.create(path, McapWriter.Options.DEFAULT)) {
 *     int schema = w.registerSchema("foxglove.LaserScan", "jsonschema", schemaBytes);
 *     int channel = w.registerChannel("laser/scan", "json", schema, Map.of());
 *     w.write(channel, logTimeNanos, publishTimeNanos, messageBytes);
 * }
 * }</pre>
 *
 * Not thread-safe: use from one thread (a recorder module's own thread). If the process dies before
 * {@link #close()}, the file lacks its last chunk and summary; {@link McapStreamReader} and
 * {@link McapReader} still read every complete record before the damage. After an I/O error the
 * writer refuses further writes.
 */
public final class McapWriter implements Closeable {

    /**
     * Writer settings.
     *
     * @param profile     Header profile, e.g. {@code ""} or {@code "ros2"}
     * @param library     Header library string (writer name and version)
     * @param compression chunk compression
     * @param chunkSize   uncompressed bytes after which a chunk is closed (&gt; 0)
     */
    public record Options(String profile, String library, Compression compression, int chunkSize) {

        /** Profile {@code ""}, zstd chunks of 1 MiB (the Python writer's default chunk size). */
        public static final Options DEFAULT = new Options("", "edu.robotics.mcap", Compression.ZSTD, 1 << 20);

        public Options {
            Objects.requireNonNull(profile, "profile");
            Objects.requireNonNull(library, "library");
            Objects.requireNonNull(compression, "compression");
            if (chunkSize <= 0) {
                throw new IllegalArgumentException("chunkSize must be positive: " + chunkSize);
            }
        }

        public Options withProfile(String v) {
            return new Options(v, library, compression, chunkSize);
        }

        public Options withLibrary(String v) {
            return new Options(profile, v, compression, chunkSize);
        }

        public Options withCompression(Compression v) {
            return new Options(profile, library, v, chunkSize);
        }

        public Options withChunkSize(int v) {
            return new Options(profile, library, compression, v);
        }
    }

    private enum Section { DATA, NONE, SUMMARY }

    private final OutputStream out;
    private final Options options;
    private long position;
    private Section section = Section.DATA;
    private final CRC32 dataCrc = new CRC32();
    private final CRC32 summaryCrc = new CRC32();
    private boolean closed;
    private IOException failure;

    private final RecordBuffer scratch = new RecordBuffer(256);
    private final Map<Integer, McapRecord.Schema> schemas = new LinkedHashMap<>();
    private final Map<Integer, McapRecord.Channel> channels = new LinkedHashMap<>();
    private final Map<Integer, long[]> nextSequence = new TreeMap<>();
    // The summary's Chunk Index records, encoded as each chunk closes: a flight recorder closes a chunk
    // every second, and kept as records with a map of message-index offsets each they held about
    // 1.3 KB per chunk on the heap (the one-hour soak's heap grew by 4-5 MB an hour); encoded, a
    // fifth of that, and nothing is re-encoded at close.
    private final java.io.ByteArrayOutputStream chunkIndexRecords = new java.io.ByteArrayOutputStream();
    private long chunkIndexCount;
    private final List<McapRecord.AttachmentIndex> attachmentIndexes = new ArrayList<>();
    private final List<McapRecord.MetadataIndex> metadataIndexes = new ArrayList<>();

    // the open chunk
    private final RecordBuffer chunk;
    private final Map<Integer, IndexEntries> chunkIndex = new TreeMap<>();
    private long chunkStartTime;
    private long chunkEndTime;
    private int chunkMessages;

    // statistics
    private long messageCount;
    private long startTime;
    private long endTime;
    private final Map<Integer, Long> channelMessageCounts = new TreeMap<>();

    private McapWriter(OutputStream out, Options options) throws IOException {
        this.out = out;
        this.options = Objects.requireNonNull(options, "options");
        this.chunk = new RecordBuffer(Math.min(options.chunkSize() + 4096, 16 << 20));
        try {
            emit(magic(), 0, MAGIC_LENGTH);
            int at = scratch.beginRecord(OP_HEADER);
            scratch.string(options.profile()).string(options.library());
            scratch.endRecord(at);
            emitScratch();
        } catch (IOException e) {
            failure = e;
            out.close();
            throw e;
        }
    }

    /** Creates (or replaces) {@code file} with default options. */
    public static McapWriter create(Path file) throws IOException {
        return create(file, Options.DEFAULT);
    }

    /** Creates (or replaces) {@code file}. */
    public static McapWriter create(Path file, Options options) throws IOException {
        return create(Files.newOutputStream(file), options);
    }

    /** Writes to {@code out}, which {@link #close()} closes. */
    public static McapWriter create(OutputStream out, Options options) throws IOException {
        return new McapWriter(new BufferedOutputStream(out, 1 << 16), options);
    }

    /**
     * Registers a schema and writes its record; registering an identical schema again returns the
     * same id.
     *
     * @param encoding schema encoding, e.g. {@code "jsonschema"}, {@code "ros2msg"}
     * @return the schema id (1, 2, ...)
     */
    public int registerSchema(String name, String encoding, byte[] data) throws IOException {
        checkOpen();
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(encoding, "encoding");
        Objects.requireNonNull(data, "data");
        for (McapRecord.Schema s : schemas.values()) {
            if (s.name().equals(name) && s.encoding().equals(encoding) && Arrays.equals(s.data(), data)) {
                return s.id();
            }
        }
        int id = schemas.size() + 1;
        if (id > 0xFFFF) {
            throw new IllegalStateException("MCAP allows at most 65535 schemas");
        }
        McapRecord.Schema schema = new McapRecord.Schema(id, name, encoding, data.clone());
        schemas.put(id, schema);
        guarded(() -> {
            encodeSchema(schema);
            emitScratch();
        });
        return id;
    }

    /** Registers a schema whose data is text (JSON Schema, ros2msg). */
    public int registerSchema(String name, String encoding, String text) throws IOException {
        return registerSchema(name, encoding, text.getBytes(StandardCharsets.UTF_8));
    }

    /**
     * Registers a channel and writes its record; an identical channel returns the same id.
     *
     * @param messageEncoding e.g. {@code "json"}, {@code "cdr"}
     * @param schemaId        an id from {@link #registerSchema}, or 0 for schemaless messages
     * @param metadata        channel metadata (e.g. {@code offered_qos_profiles} for the ros2 profile)
     * @return the channel id (1, 2, ...)
     */
    public int registerChannel(String topic, String messageEncoding, int schemaId, Map<String, String> metadata)
            throws IOException {
        checkOpen();
        Objects.requireNonNull(topic, "topic");
        Objects.requireNonNull(messageEncoding, "messageEncoding");
        Objects.requireNonNull(metadata, "metadata");
        if (schemaId != 0 && !schemas.containsKey(schemaId)) {
            throw new IllegalArgumentException("unknown schema id " + schemaId);
        }
        for (McapRecord.Channel c : channels.values()) {
            if (c.topic().equals(topic) && c.messageEncoding().equals(messageEncoding) && c.schemaId() == schemaId
                    && c.metadata().equals(metadata)) {
                return c.id();
            }
        }
        int id = channels.size() + 1;
        if (id > 0xFFFF) {
            throw new IllegalStateException("MCAP allows at most 65535 channels");
        }
        McapRecord.Channel channel = new McapRecord.Channel(id, schemaId, topic, messageEncoding, metadata);
        channels.put(id, channel);
        nextSequence.put(id, new long[1]);
        guarded(() -> {
            encodeChannel(channel);
            emitScratch();
        });
        return id;
    }

    /** The registered channel with this id, or null. */
    public McapRecord.Channel channel(int channelId) {
        return channels.get(channelId);
    }

    /**
     * Writes a message with the channel's next sequence number: 0 for its first message, then one
     * more than the sequence of the channel's previous message.
     *
     * @param logTime     nanoseconds, &ge; 0: when the message was recorded (readers order by it)
     * @param publishTime nanoseconds, &ge; 0: when it was produced (e.g. scan acquisition time)
     */
    public void write(int channelId, long logTime, long publishTime, byte[] data) throws IOException {
        long[] seq = nextSequence.get(channelId);
        write(channelId, seq == null ? 0 : seq[0], logTime, publishTime, data);
    }

    /** Writes a message with an explicit sequence number (u32, 0 .. 2^32-1). */
    public void write(int channelId, long sequence, long logTime, long publishTime, byte[] data) throws IOException {
        checkOpen();
        if (!channels.containsKey(channelId)) {
            throw new IllegalArgumentException("unknown channel id " + channelId);
        }
        if (logTime < 0 || publishTime < 0) {
            throw new IllegalArgumentException("MCAP timestamps are nanoseconds >= 0, got log time " + logTime
                    + ", publish time " + publishTime);
        }
        if (sequence < 0 || sequence > 0xFFFF_FFFFL) {
            throw new IllegalArgumentException("sequence must fit in u32: " + sequence);
        }
        Objects.requireNonNull(data, "data");
        nextSequence.get(channelId)[0] = (sequence + 1) & 0xFFFF_FFFFL;
        int offset = chunk.size();
        int at = chunk.beginRecord(OP_MESSAGE);
        chunk.u16(channelId).u32(sequence).u64(logTime).u64(publishTime).raw(data, 0, data.length);
        chunk.endRecord(at);
        chunkIndex.computeIfAbsent(channelId, k -> new IndexEntries()).add(logTime, offset);
        if (chunkMessages == 0 || logTime < chunkStartTime) {
            chunkStartTime = logTime;
        }
        if (chunkMessages == 0 || logTime > chunkEndTime) {
            chunkEndTime = logTime;
        }
        chunkMessages++;
        if (messageCount == 0 || logTime < startTime) {
            startTime = logTime;
        }
        if (messageCount == 0 || logTime > endTime) {
            endTime = logTime;
        }
        messageCount++;
        channelMessageCounts.merge(channelId, 1L, Long::sum);
        if (chunk.size() >= options.chunkSize()) {
            guarded(this::writeChunk);
        }
    }

    /** Writes an Attachment record (with CRC) and indexes it in the summary. */
    public void writeAttachment(String name, String mediaType, long logTime, long createTime, byte[] data)
            throws IOException {
        checkOpen();
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(mediaType, "mediaType");
        Objects.requireNonNull(data, "data");
        if (logTime < 0 || createTime < 0) {
            throw new IllegalArgumentException("MCAP timestamps are nanoseconds >= 0");
        }
        guarded(() -> {
            scratch.reset();
            int at = scratch.beginRecord(OP_ATTACHMENT);
            scratch.u64(logTime).u64(createTime).string(name).string(mediaType).bytesU64(data);
            CRC32 crc = new CRC32();
            crc.update(scratch.array(), at + RECORD_PREFIX_LENGTH, scratch.size() - at - RECORD_PREFIX_LENGTH);
            scratch.u32(crc.getValue());
            scratch.endRecord(at);
            long offset = position;
            long length = scratch.size();
            emitScratch();
            attachmentIndexes.add(new McapRecord.AttachmentIndex(offset, length, logTime, createTime, data.length,
                    name, mediaType));
        });
    }

    /** Writes a Metadata record and indexes it in the summary. */
    public void writeMetadata(String name, Map<String, String> metadata) throws IOException {
        checkOpen();
        Objects.requireNonNull(name, "name");
        Objects.requireNonNull(metadata, "metadata");
        guarded(() -> {
            scratch.reset();
            int at = scratch.beginRecord(OP_METADATA);
            scratch.string(name).stringMap(metadata);
            scratch.endRecord(at);
            long offset = position;
            long length = scratch.size();
            emitScratch();
            metadataIndexes.add(new McapRecord.MetadataIndex(offset, length, name));
        });
    }

    /**
     * Closes the open chunk (if it holds messages) and flushes everything written so far to the
     * underlying stream, so that a crash after this loses nothing before it.
     */
    public void flush() throws IOException {
        checkOpen();
        guarded(() -> {
            writeChunk();
            out.flush();
        });
    }

    /** Messages written so far. */
    public long messageCount() {
        return messageCount;
    }

    /** Bytes written to the stream so far (excluding the open chunk). */
    public long position() {
        return position;
    }

    /** Writes the last chunk, DataEnd, the summary and the Footer, and closes the stream. Idempotent. */
    @Override
    public void close() throws IOException {
        if (closed) {
            return;
        }
        closed = true;
        try {
            if (failure == null) {
                writeChunk();
                writeEnd();
                out.flush();
            }
        } finally {
            out.close();
        }
    }

    private void writeEnd() throws IOException {
        long crc = dataCrc.getValue();
        section = Section.NONE;
        scratch.reset();
        int at = scratch.beginRecord(OP_DATA_END);
        scratch.u32(crc);
        scratch.endRecord(at);
        emitScratch();

        section = Section.SUMMARY;
        long summaryStart = position;
        List<McapRecord.SummaryOffset> groups = new ArrayList<>();
        long groupStart = position;
        for (McapRecord.Schema s : schemas.values()) {
            encodeSchema(s);
            emitScratch();
        }
        groupStart = endGroup(groups, OP_SCHEMA, groupStart);
        for (McapRecord.Channel c : channels.values()) {
            encodeChannel(c);
            emitScratch();
        }
        groupStart = endGroup(groups, OP_CHANNEL, groupStart);
        scratch.reset();
        at = scratch.beginRecord(OP_STATISTICS);
        scratch.u64(messageCount).u16(schemas.size()).u32(channels.size()).u32(attachmentIndexes.size())
                .u32(metadataIndexes.size()).u32((int) chunkIndexCount)
                .u64(messageCount == 0 ? 0 : startTime).u64(messageCount == 0 ? 0 : endTime)
                .u16u64Map(channelMessageCounts);
        scratch.endRecord(at);
        emitScratch();
        groupStart = endGroup(groups, OP_STATISTICS, groupStart);
        byte[] chunkIndexBytes = chunkIndexRecords.toByteArray();
        emit(chunkIndexBytes, 0, chunkIndexBytes.length);
        groupStart = endGroup(groups, OP_CHUNK_INDEX, groupStart);
        for (McapRecord.AttachmentIndex a : attachmentIndexes) {
            scratch.reset();
            at = scratch.beginRecord(OP_ATTACHMENT_INDEX);
            scratch.u64(a.offset()).u64(a.length()).u64(a.logTime()).u64(a.createTime()).u64(a.dataSize())
                    .string(a.name()).string(a.mediaType());
            scratch.endRecord(at);
            emitScratch();
        }
        groupStart = endGroup(groups, OP_ATTACHMENT_INDEX, groupStart);
        for (McapRecord.MetadataIndex m : metadataIndexes) {
            scratch.reset();
            at = scratch.beginRecord(OP_METADATA_INDEX);
            scratch.u64(m.offset()).u64(m.length()).string(m.name());
            scratch.endRecord(at);
            emitScratch();
        }
        endGroup(groups, OP_METADATA_INDEX, groupStart);

        long summaryOffsetStart = position;
        for (McapRecord.SummaryOffset g : groups) {
            scratch.reset();
            at = scratch.beginRecord(OP_SUMMARY_OFFSET);
            scratch.u8(g.groupOpcode()).u64(g.groupStart()).u64(g.groupLength());
            scratch.endRecord(at);
            emitScratch();
        }
        scratch.reset();
        at = scratch.beginRecord(OP_FOOTER);
        scratch.u64(summaryStart).u64(summaryOffsetStart);
        scratch.endRecord(at, 4); // the CRC covers the Footer's prefix, so fix its length first
        summaryCrc.update(scratch.array(), 0, scratch.size());
        scratch.u32(summaryCrc.getValue());
        section = Section.NONE;
        emitScratch();
        emit(magic(), 0, MAGIC_LENGTH);
    }

    /** Records a SummaryOffset for the group that started at {@code groupStart}, if it is not empty. */
    private long endGroup(List<McapRecord.SummaryOffset> groups, int opcode, long groupStart) {
        if (position > groupStart) {
            groups.add(new McapRecord.SummaryOffset(opcode, groupStart, position - groupStart));
        }
        return position;
    }

    private void writeChunk() throws IOException {
        if (chunk.size() == 0) {
            return;
        }
        byte[] records = chunk.array();
        int size = chunk.size();
        CRC32 crc = new CRC32();
        crc.update(records, 0, size);
        byte[] compressed = options.compression().compress(records, 0, size);
        long chunkStart = position;
        scratch.reset();
        int at = scratch.beginRecord(OP_CHUNK);
        scratch.u64(chunkStartTime).u64(chunkEndTime).u64(size).u32(crc.getValue())
                .string(options.compression().mcapName()).u64(compressed.length);
        scratch.endRecord(at, compressed.length);
        emitScratch();
        emit(compressed, 0, compressed.length);
        long chunkLength = position - chunkStart;

        Map<Integer, Long> indexOffsets = new LinkedHashMap<>();
        long indexStart = position;
        for (Map.Entry<Integer, IndexEntries> e : chunkIndex.entrySet()) {
            indexOffsets.put(e.getKey(), position);
            scratch.reset();
            at = scratch.beginRecord(OP_MESSAGE_INDEX);
            scratch.u16(e.getKey());
            e.getValue().encodeSorted(scratch);
            scratch.endRecord(at);
            emitScratch();
        }
        scratch.reset();
        at = scratch.beginRecord(OP_CHUNK_INDEX);
        scratch.u64(chunkStartTime).u64(chunkEndTime).u64(chunkStart).u64(chunkLength).u16u64Map(indexOffsets)
                .u64(position - indexStart).string(options.compression().mcapName()).u64(compressed.length).u64(size);
        scratch.endRecord(at);
        chunkIndexRecords.write(scratch.array(), 0, scratch.size());
        chunkIndexCount++;
        chunk.reset();
        chunkIndex.clear();
        chunkMessages = 0;
    }

    private void encodeSchema(McapRecord.Schema s) {
        scratch.reset();
        int at = scratch.beginRecord(OP_SCHEMA);
        scratch.u16(s.id()).string(s.name()).string(s.encoding()).bytesU32(s.data());
        scratch.endRecord(at);
    }

    private void encodeChannel(McapRecord.Channel c) {
        scratch.reset();
        int at = scratch.beginRecord(OP_CHANNEL);
        scratch.u16(c.id()).u16(c.schemaId()).string(c.topic()).string(c.messageEncoding()).stringMap(c.metadata());
        scratch.endRecord(at);
    }

    private void emitScratch() throws IOException {
        emit(scratch.array(), 0, scratch.size());
    }

    private void emit(byte[] b, int off, int len) throws IOException {
        out.write(b, off, len);
        position += len;
        if (section == Section.DATA) {
            dataCrc.update(b, off, len);
        } else if (section == Section.SUMMARY) {
            summaryCrc.update(b, off, len);
        }
    }

    private void checkOpen() throws IOException {
        if (closed) {
            throw new IllegalStateException("writer is closed");
        }
        if (failure != null) {
            throw new IOException("writer failed earlier; the file is incomplete", failure);
        }
    }

    private interface IoAction {
        void run() throws IOException;
    }

    private void guarded(IoAction action) throws IOException {
        try {
            action.run();
        } catch (IOException e) {
            failure = e;
            throw e;
        }
    }

    /** One channel's (log time, offset) entries in the open chunk, in write order. */
    private static final class IndexEntries {
        private long[] times = new long[64];
        private long[] offsets = new long[64];
        private int n;
        private boolean sorted = true;

        void add(long time, long offset) {
            if (n == times.length) {
                times = Arrays.copyOf(times, n * 2);
                offsets = Arrays.copyOf(offsets, n * 2);
            }
            if (n > 0 && time < times[n - 1]) {
                sorted = false;
            }
            times[n] = time;
            offsets[n] = offset;
            n++;
        }

        /** Writes the records array sorted by log time (stable: ties keep file order). */
        void encodeSorted(RecordBuffer out) {
            Integer[] order = new Integer[n];
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
            if (!sorted) {
                Arrays.sort(order, (a, b) -> Long.compare(times[a], times[b]));
            }
            out.u32(16L * n);
            for (int i : order) {
                out.u64(times[i]).u64(offsets[i]);
            }
        }
    }
}
