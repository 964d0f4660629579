package edu.robotics.framework.runtime.injection;

/**
 * Text a client sent, made safe to put in a log line or a refusal: every character that could end or
 * rewrite a line — CR, LF, the other C0 and C1 controls, DEL, the Unicode line and paragraph
 * separators, the bidirectional overrides — is written as an escape ({@code \n}, {@code \r},
 * {@code \t}, and a backslash-u escape for the others: U+2028 as backslash, u, 2028), so a value
 * cannot forge a log line; and long text is cut, saying how
 * much was left out, so a megabyte of parameter is not echoed. Unauthenticated clients reach the log
 * through these values: everything a client sent goes through here before it is logged.
 */
final class ClientText {
    /** Characters of one client value shown in a message. */
    static final int MAX_VALUE_CHARS = 200;
    /** Characters of a whole refusal message (which may hold several values and the system's words). */
    static final int MAX_MESSAGE_CHARS = 2000;

    private ClientText() {
    }

    /** One value a client sent, escaped and cut to {@link #MAX_VALUE_CHARS}. */
    static String value(String v) {
        return safe(v, MAX_VALUE_CHARS);
    }

    /** A message that may hold client values, escaped and cut to {@link #MAX_MESSAGE_CHARS}. */
    static String message(String m) {
        return safe(m, MAX_MESSAGE_CHARS);
    }

    /** {@code text} with every line-breaking or line-rewriting character escaped, at most {@code max} of its characters. */
    static String safe(String text, int max) {
        if (text == null) {
            return "null";
        }
        int shown = Math.min(text.length(), max);
        if (shown < text.length() && Character.isHighSurrogate(text.charAt(shown - 1))) {
            shown--; // never cut a character in half
        }
        StringBuilder sb = new StringBuilder(shown + 16);
        for (int i = 0; i < shown; i++) {
            char c = text.charAt(i);
            switch (c) {
                case '\n' -> sb.append("\\n");
                case '\r' -> sb.append("\\r");
                case '\t' -> sb.append("\\t");
                default -> {
                    if (breaksLines(c)) {
                        sb.append(String.format("\\u%04X", (int) c));
                    } else {
                        sb.append(c);
                    }
                }
            }
        }
        if (shown < text.length()) {
            sb.append("... (").append(text.length() - shown).append(" more)");
        }
        return sb.toString();
    }

    private static boolean breaksLines(char c) {
        return c < 0x20 || (c >= 0x7F && c <= 0x9F) // C0, DEL, C1 (NEL 0085 among them)
                || c == '\u2028' || c == '\u2029' // line and paragraph separators
                || (c >= '\u202A' && c <= '\u202E') || (c >= '\u2066' && c <= '\u2069') // bidirectional overrides
                || c == '\u200E' || c == '\u200F' || c == '\u061C';
    }
}
