package edu.robotics.framework.runtime.injection;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.nio.charset.StandardCharsets;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.Size;
import org.junit.jupiter.api.Test;

/** The strict key=value header format of the injection protocol. */
class HeaderTest {

    private static Header decode(String text) throws ProtocolException {
        return Header.decode(text.getBytes(StandardCharsets.UTF_8));
    }

    @Property(tries = 300)
    void anyValueSurvivesEncodingAndDecoding(@ForAll @Size(max = 5) java.util.List<String> values) throws Exception {
        Header.Builder b = Header.builder();
        for (String v : values) {
            b.add("param", v);
        }
        Header h = b.add("op", "inject").build();
        assertThat(Header.decode(h.encode()).fields()).isEqualTo(h.fields());
    }

    @Test
    void repeatedKeysKeepTheirOrder() throws Exception {
        Header h = decode("op=inject\nparam=a=1\nparam=b=2\n");
        assertThat(h.all("param")).containsExactly("a=1", "b=2");
        assertThat(h.first("op")).contains("inject");
        assertThat(h.keys()).containsExactly("op", "param");
    }

    @Test
    void escapesDecodeToBackslashLineFeedAndCarriageReturn() throws Exception {
        assertThat(decode("message=a\\\\b\\nc\\rd\n").first("message")).contains("a\\b\nc\rd");
    }

    @Test
    void anEmptyValueIsAllowed() throws Exception {
        assertThat(decode("last_error=\n").first("last_error")).contains("");
    }

    @Test
    void aLastLineWithoutLineFeedIsRefused() {
        assertThatThrownBy(() -> decode("op=list")).isInstanceOf(ProtocolException.class)
                .hasMessageContaining("does not end in LF")
                .extracting(e -> ((ProtocolException) e).code()).isEqualTo(ErrorCode.BAD_HEADER);
    }

    @Test
    void aLineWithoutEqualsIsRefused() {
        assertThatThrownBy(() -> decode("op=list\nhello\n")).hasMessageContaining("header line 2 is not key=value");
    }

    @Test
    void keysAreLowerCaseWordsJoinedByDots() throws Exception {
        assertThat(decode("module.12.rate_hz=1.0\n").first("module.12.rate_hz")).contains("1.0");
        assertThatThrownBy(() -> decode("Op=list\n")).hasMessageContaining("'Op' is not a key");
        assertThatThrownBy(() -> decode("=list\n")).hasMessageContaining("is not a key");
        assertThatThrownBy(() -> decode("op..x=list\n")).hasMessageContaining("is not a key");
    }

    @Test
    void anUnknownEscapeOrALoneBackslashIsRefused() {
        assertThatThrownBy(() -> decode("message=a\\tb\n")).hasMessageContaining("unknown escape \\t");
        assertThatThrownBy(() -> decode("message=a\\\n")).hasMessageContaining("lone backslash");
    }

    @Test
    void aRawCarriageReturnIsRefused() {
        assertThatThrownBy(() -> decode("op=list\r\n")).hasMessageContaining("raw CR");
    }

    @Test
    void bytesThatAreNotUtf8AreRefused() {
        assertThatThrownBy(() -> Header.decode(new byte[] {'o', 'p', '=', (byte) 0xC3, (byte) 0x28, '\n'}))
                .hasMessageContaining("not UTF-8");
    }

    @Test
    void theBuilderRefusesABadKey() {
        assertThatThrownBy(() -> Header.builder().add("Bad Key", "x")).isInstanceOf(IllegalArgumentException.class);
    }

    @Test
    void toStringHidesTheToken() {
        Header h = Header.builder().add("op", "hello").add("token", "s3cret").build();
        assertThat(h.toString()).contains("op=hello").doesNotContain("s3cret");
    }
}
