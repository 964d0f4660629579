package edu.robotics.framework.runtime.injection;

import java.nio.ByteBuffer;
import java.nio.charset.CharacterCodingException;
import java.nio.charset.CodingErrorAction;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.regex.Pattern;

/**
 * The text part of every request and reply of the injection protocol: an ordered list of
 * {@code key=value} fields, one per line. The format is deliberately small and strict, so a parser
 * by hand is easy to get right: UTF-8 (malformed bytes are an error), every line ends in LF,
 * keys are lower-case words joined by dots, values escape backslash, LF and CR as {@code \\},
 * {@code \n} and {@code \r} (any other escape is an error). A key may repeat; which keys may is
 * up to the operation, not the format.
 */
public final class Header {
    private static final Pattern KEY = Pattern.compile("[a-z][a-z0-9_]*(\\.[a-z0-9_]+)*");
    private static final int MAX_KEY = 100;

    /** One field. */
    public record Field(String key, String value) {
    }

    private final List<Field> fields;

    private Header(List<Field> fields) {
        this.fields = List.copyOf(fields);
    }

    /** Starts a header. */
    public static Builder builder() {
        return new Builder();
    }

    /** Builds a header field by field, checking every key. */
    public static final class Builder {
        private final List<Field> fields = new ArrayList<>();

        private Builder() {
        }

        public Builder add(String key, String value) {
            if (!validKey(key)) {
                throw new IllegalArgumentException("'" + key + "' is not a header key");
            }
            fields.add(new Field(key, value));
            return this;
        }

        public Builder add(String key, long value) {
            return add(key, Long.toString(value));
        }

        public Header build() {
            return new Header(fields);
        }
    }

    /** Whether {@code key} may be a header key. */
    public static boolean validKey(String key) {
        return key.length() <= MAX_KEY && KEY.matcher(key).matches();
    }

    public List<Field> fields() {
        return fields;
    }

    /** The value of the first field with this key. */
    public Optional<String> first(String key) {
        for (Field f : fields) {
            if (f.key.equals(key)) {
                return Optional.of(f.value);
            }
        }
        return Optional.empty();
    }

    /** Every value of this key, in order. */
    public List<String> all(String key) {
        List<String> out = new ArrayList<>();
        for (Field f : fields) {
            if (f.key.equals(key)) {
                out.add(f.value);
            }
        }
        return out;
    }

    /** The distinct keys, in order of first appearance. */
    public Set<String> keys() {
        Set<String> out = new LinkedHashSet<>();
        for (Field f : fields) {
            out.add(f.key);
        }
        return out;
    }

    /** The header as UTF-8 bytes. */
    public byte[] encode() {
        StringBuilder sb = new StringBuilder();
        for (Field f : fields) {
            sb.append(f.key).append('=');
            escape(f.value, sb);
            sb.append('\n');
        }
        return sb.toString().getBytes(StandardCharsets.UTF_8);
    }

    private static void escape(String value, StringBuilder out) {
        for (int i = 0; i < value.length(); i++) {
            char c = value.charAt(i);
            switch (c) {
                case '\\' -> out.append("\\\\");
                case '\n' -> out.append("\\n");
                case '\r' -> out.append("\\r");
                default -> out.append(c);
            }
        }
    }

    /** Parses header bytes, refusing anything that is not exactly the format above. */
    public static Header decode(byte[] bytes) throws ProtocolException {
        String text;
        try {
            text = StandardCharsets.UTF_8.newDecoder().onMalformedInput(CodingErrorAction.REPORT)
                    .onUnmappableCharacter(CodingErrorAction.REPORT).decode(ByteBuffer.wrap(bytes)).toString();
        } catch (CharacterCodingException e) {
            throw new ProtocolException(ErrorCode.BAD_HEADER, "the header is not UTF-8 text");
        }
        if (!text.isEmpty() && text.charAt(text.length() - 1) != '\n') {
            throw new ProtocolException(ErrorCode.BAD_HEADER, "the header's last line does not end in LF");
        }
        List<Field> fields = new ArrayList<>();
        int start = 0;
        int lineNo = 0;
        while (start < text.length()) {
            int end = text.indexOf('\n', start);
            String line = text.substring(start, end);
            lineNo++;
            start = end + 1;
            int eq = line.indexOf('=');
            if (eq < 0) {
                throw new ProtocolException(ErrorCode.BAD_HEADER, "header line " + lineNo + " is not key=value");
            }
            String key = line.substring(0, eq);
            if (!validKey(key)) {
                throw new ProtocolException(ErrorCode.BAD_HEADER, "header line " + lineNo + ": '" + abbreviate(key)
                        + "' is not a key (lower-case words joined by dots)");
            }
            fields.add(new Field(key, unescape(line.substring(eq + 1), lineNo)));
        }
        return new Header(fields);
    }

    private static String unescape(String raw, int lineNo) throws ProtocolException {
        StringBuilder sb = new StringBuilder(raw.length());
        for (int i = 0; i < raw.length(); i++) {
            char c = raw.charAt(i);
            if (c == '\r') {
                throw new ProtocolException(ErrorCode.BAD_HEADER, "header line " + lineNo
                        + " contains a raw CR (write \\r)");
            }
            if (c != '\\') {
                sb.append(c);
                continue;
            }
            if (++i == raw.length()) {
                throw new ProtocolException(ErrorCode.BAD_HEADER, "header line " + lineNo + " ends in a lone backslash");
            }
            switch (raw.charAt(i)) {
                case '\\' -> sb.append('\\');
                case 'n' -> sb.append('\n');
                case 'r' -> sb.append('\r');
                default -> throw new ProtocolException(ErrorCode.BAD_HEADER, "header line " + lineNo
                        + ": unknown escape \\" + raw.charAt(i) + " (only \\\\, \\n and \\r)");
            }
        }
        return sb.toString();
    }

    private static String abbreviate(String s) {
        return s.length() <= 40 ? s : s.substring(0, 40) + "...";
    }

    @Override
    public String toString() {
        StringBuilder sb = new StringBuilder();
        for (Field f : fields) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(f.key).append('=').append(f.key.equals("token") ? "<hidden>" : f.value);
        }
        return sb.toString();
    }
}
