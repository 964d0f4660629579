package edu.robotics.framework;

import static org.assertj.core.api.Assertions.assertThat;

import org.junit.jupiter.api.Test;

/** Host syntax as configuration values give it: literals and names, checked without DNS. */
class HostSyntaxTest {

    @Test
    void ipv4LiteralsAreFourNumbersUpTo255() {
        assertThat(HostSyntax.valid("127.0.0.1")).isTrue();
        assertThat(HostSyntax.valid("0.0.0.0")).isTrue();
        assertThat(HostSyntax.problem("256.1.1.1")).contains("not an IPv4 address");
        assertThat(HostSyntax.problem("10.1.1")).contains("not an IPv4 address");
        assertThat(HostSyntax.problem("1..2.3")).contains("not an IPv4 address");
    }

    @Test
    void ipv6LiteralsInEveryUsualFormAndNothingElse() {
        for (String ok : new String[] {"::", "::1", "[::1]", "fe80::1%eth0", "2001:db8::8a2e:370:7334",
            "1:2:3:4:5:6:7:8", "::ffff:192.0.2.1", "[2001:db8::1]"}) {
            assertThat(HostSyntax.problem(ok)).as(ok).isNull();
        }
        for (String bad : new String[] {"[[[", "[::1", "::1]", "1:2:3:4:5:6:7:8:9", "1::2::3", "12345::", "g::1",
            "1:2:3:4:5:6:7", "fe80::1%", "::ffff:300.0.2.1"}) {
            assertThat(HostSyntax.problem(bad)).as(bad).contains("not an IPv6 address");
        }
    }

    @Test
    void hostNamesAreLabelsOfLettersDigitsAndHyphens() {
        assertThat(HostSyntax.valid("localhost")).isTrue();
        assertThat(HostSyntax.valid("not.a.real.host.invalid")).as("syntax only: no DNS").isTrue();
        assertThat(HostSyntax.valid("p3at-1.lab.example.org.")).isTrue();
        assertThat(HostSyntax.problem("-p3at")).contains("not a host name");
        assertThat(HostSyntax.problem("p3at_1")).contains("not a host name");
        assertThat(HostSyntax.problem("a..b")).contains("not a host name");
        assertThat(HostSyntax.problem("not a host")).contains("not a host name");
        assertThat(HostSyntax.problem("x".repeat(64) + ".org")).contains("not a host name");
        assertThat(HostSyntax.problem(("a".repeat(60) + ".").repeat(5))).contains("longer than a host name");
        assertThat(HostSyntax.problem("")).contains("empty host");
    }
}
