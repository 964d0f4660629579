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

    @Property
    void composingWithTheInverseGivesTheOrigin(@ForAll @DoubleRange(min = -5000, max = 5000) double x,
                                               @ForAll @DoubleRange(min = -5000, max = 5000) double y,
                                               @ForAll @DoubleRange(min = -4, max = 4) double h) {
        Pose2D p = new Pose2D(x, y, h);
        Pose2D o = p.compose(p.inverse());
        assertThat(o.xMm()).isCloseTo(0, within(1e-6));
        assertThat(o.yMm()).isCloseTo(0, within(1e-6));
        assertThat(o.headingRad()).isCloseTo(0, within(1e-12));
    }

    @Test
    void composePlacesAChildFrameInTheParent() {
        Pose2D robot = new Pose2D(1000, 2000, Math.PI / 2);
        Pose2D laser = robot.compose(new Pose2D(160, 0, Math.PI / 4));
        assertThat(laser.xMm()).isCloseTo(1000, within(1e-9));
        assertThat(laser.yMm()).isCloseTo(2160, within(1e-9));
        assertThat(laser.headingRad()).isCloseTo(3 * Math.PI / 4, within(1e-12));
    }

    @Test
    void parsesAMountInMillimetresAndDegrees() {
        Pose2D m = Pose2D.parse(" 160, -20 ,90");
        assertThat(m.xMm()).isEqualTo(160);
        assertThat(m.yMm()).isEqualTo(-20);
        assertThat(m.headingRad()).isCloseTo(Math.PI / 2, within(1e-12));
    }

    @Test
    void refusesAMountThatIsNotThreeNumbers() {
        for (String bad : new String[] {"160,0", "160,0,0,0", "a,0,0", "160,,0", "NaN,0,0", "1e400,0,0"}) {
            org.assertj.core.api.Assertions.assertThatThrownBy(() -> Pose2D.parse(bad))
                    .isInstanceOf(IllegalArgumentException.class).hasMessageContaining("X_MM,Y_MM,HEADING_DEG");
        }
    }
}
