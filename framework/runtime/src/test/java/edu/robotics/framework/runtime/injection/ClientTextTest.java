package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** How client text is made safe for the log. */
class ClientTextTest {

    @Test
    void lineEndsAndControlsAreEscapedAndPlainTextIsKept() {
        assertThat(ClientText.value("a\nb\rc\td")).isEqualTo("a\\nb\\rc\\td");
        assertThat(ClientText.value("\u0000\u001B\u007F\u0085\u009F")).isEqualTo("\\u0000\\u001B\\u007F\\u0085\\u009F");
        assertThat(ClientText.value("x\u2028y\u2029z")).isEqualTo("x\\u2028y\\u2029z");
        assertThat(ClientText.value("\u202Eevil\u2066")).isEqualTo("\\u202Eevil\\u2066");
        assertThat(ClientText.value("Grüße, naïve 日本 🤖 C:\\path")).isEqualTo("Grüße, naïve 日本 🤖 C:\\path");
    }

    @Test
    void longValuesAreCutSayingHowMuchWasLeftOut() {
        assertThat(ClientText.value("y".repeat(1000))).isEqualTo("y".repeat(200) + "... (800 more)");
        assertThat(ClientText.value("y".repeat(200))).isEqualTo("y".repeat(200));
        assertThat(ClientText.message("z".repeat(2001))).endsWith("... (1 more)");
    }

    @Test
    void aCutNeverSplitsACharacter() {
        String robots = "🤖".repeat(150); // 300 chars: surrogate pairs
        String shown = ClientText.value(robots);
        assertThat(shown).startsWith("🤖".repeat(100) + "... (");
    }
}
