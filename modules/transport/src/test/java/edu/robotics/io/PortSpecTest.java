package edu.robotics.io;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import org.junit.jupiter.api.Test;

class PortSpecTest {

    @Test
    void parsesTcpHostAndPort() {
        PortSpec p = PortSpec.parse("tcp://localhost:8101");
        assertThat(p.tcp()).isTrue();
        assertThat(p.host()).isEqualTo("localhost");
        assertThat(p.port()).isEqualTo(8101);
    }

    @Test
    void parsesBracketedIpv6() {
        PortSpec p = PortSpec.parse("tcp://[::1]:2000");
        assertThat(p.host()).isEqualTo("::1");
        assertThat(p.port()).isEqualTo(2000);
    }

    @Test
    void anythingElseIsASerialDevice() {
        PortSpec p = PortSpec.parse("/dev/ttyUSB0");
        assertThat(p.tcp()).isFalse();
        assertThat(p.device()).isEqualTo("/dev/ttyUSB0");
    }

    @Test
    void rejectsMissingOrBadPorts() {
        assertThatThrownBy(() -> PortSpec.parse("tcp://localhost")).hasMessageContaining("tcp://host:port");
        assertThatThrownBy(() -> PortSpec.parse("tcp://localhost:99999")).hasMessageContaining("1-65535");
        assertThatThrownBy(() -> PortSpec.parse("udp://x:1")).hasMessageContaining("only tcp://");
        assertThatThrownBy(() -> PortSpec.parse(" ")).hasMessageContaining("empty port");
    }

    @Test
    void rejectsAHostThatIsNoHost() {
        assertThatThrownBy(() -> PortSpec.parse("tcp://[[[:8101")).hasMessageContaining("has a bad host")
                .hasMessageContaining("not an IPv6 address");
        assertThatThrownBy(() -> PortSpec.parse("tcp://my_robot:8101")).hasMessageContaining("not a host name");
        assertThatThrownBy(() -> PortSpec.parse("tcp://::1:8101")).hasMessageContaining("in brackets");
    }

    @Test
    void theSyntaxCheckForDeclarationsSaysWhatParseSays() {
        assertThat(edu.robotics.io.driver.PortParameters.SYNTAX.problem("tcp://localhost:8101")).isNull();
        assertThat(edu.robotics.io.driver.PortParameters.SYNTAX.problem("/dev/ttyUSB0")).isNull();
        assertThat(edu.robotics.io.driver.PortParameters.SYNTAX.problem("tcp://[[[:x")).contains("has a bad host");
    }
}
