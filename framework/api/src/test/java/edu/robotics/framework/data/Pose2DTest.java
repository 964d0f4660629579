package edu.robotics.framework.data;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.DoubleRange;
import org.junit.jupiter.api.Test;

class Pose2DTest {

    @Property
    void headingIsAlwaysNormalised(@ForAll @DoubleRange(min = -1000, max = 1000) double heading) {
        double h = new Pose2D(0, 0, heading).headingRad();
        assertThat(h).isGreaterThan(-Math.PI).isLessThanOrEqualTo(Math.PI);
        assertThat(Math.cos(h)).isCloseTo(Math.cos(heading), within(1e-9));
        assertThat(Math.sin(h)).isCloseTo(Math.sin(heading), within(1e-9));
    }

    @Test
    void transformsAPointFromTheRobotFrame() {
        Pose2D robot = new Pose2D(1000, 2000, Math.PI / 2);
        double[] p = robot.transformPoint(160, 0);
        assertThat(p[0]).isCloseTo(1000, within(1e-9));
        assertThat(p[1]).isCloseTo(2160, within(1e-9));
    }

    @Test
    void interpolatesHeadingAcrossTheWrap() {
        Pose2D a = new Pose2D(0, 0, Math.toRadians(170));
        Pose2D b = new Pose2D(100, 0, Math.toRadians(-170));
        Pose2D mid = a.interpolate(b, 0.5);
        assertThat(Math.abs(mid.headingRad())).isCloseTo(Math.PI, within(1e-9));
        assertThat(mid.xMm()).isCloseTo(50, within(1e-9));
    }
}
