package edu.robotics.framework;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;
import org.junit.jupiter.api.Test;

class ParameterSpecTest {

    private static ParameterSpec real(double min, double max, boolean exclusive) {
        return new ParameterSpec("ObjectSensor.lambda_deg", ParameterType.REAL, "10", false, min, max, exclusive,
                List.of(), "worst incidence angle, degrees");
    }

    @Test
    void acceptsValuesInsideTheRange() {
        assertThat(real(0.5, 89, true).validate(" 10 ")).isNull();
        assertThat(real(0.5, 89, true).validate("89")).isNull();
    }

    @Test
    void exclusiveMinimumRejectsTheBoundItself() {
        assertThat(real(0.5, 89, true).validate("0.5"))
                .contains("out of range").contains("(0.5, 89]").contains("degrees");
        assertThat(real(0.5, 89, false).validate("0.5")).isNull();
    }

    @Test
    void rejectsTextAndNonFiniteNumbers() {
        assertThat(real(0, 10, false).validate("ten")).contains("not a number");
        assertThat(real(0, 10, false).validate("NaN")).contains("not a finite number");
    }

    @Test
    void integersMustBeWholeAndInRange() {
        ParameterSpec baud = new ParameterSpec("lms200.baud", ParameterType.INTEGER, "38400", false, 9600, 500000,
                false, List.of(), "serial baud rate");
        assertThat(baud.validate("38400")).isNull();
        assertThat(baud.validate("38400.5")).contains("not an integer");
        assertThat(baud.validate("1200")).contains("out of range").contains("[9600, 500000]");
    }

    @Test
    void integerBoundsPrintAsIntegersAndAMissingBoundIsLeftOut() {
        ParameterSpec seed = new ParameterSpec("RandomWalkAdviser.seed", ParameterType.INTEGER, null, false,
                Long.MIN_VALUE, Long.MAX_VALUE, false, List.of(), "random seed");
        assertThat(seed.validate("x")).isEqualTo("RandomWalkAdviser.seed=x is not an integer: expected an integer"
                + " (random seed)");
        ParameterSpec count = new ParameterSpec("x.count", ParameterType.INTEGER, "1", false, 0, Long.MAX_VALUE,
                false, List.of(), "");
        assertThat(count.validate("-1")).endsWith("expected an integer >= 0");
        ParameterSpec big = new ParameterSpec("x.big", ParameterType.INTEGER, "1", false, -(1L << 60), 1L << 60,
                false, List.of(), "");
        assertThat(big.rangeText()).isEqualTo("an integer in [-1152921504606846976, 1152921504606846976]");
        assertThat(big.rangeText()).doesNotContain("E");
    }

    @Test
    void aRealWithoutAnUpperBoundSaysSo() {
        assertThat(real(0, Double.POSITIVE_INFINITY, true).rangeText()).isEqualTo("a number > 0 (worst incidence"
                + " angle, degrees)");
    }

    @Test
    void choicesListTheAllowedWords() {
        ParameterSpec v = new ParameterSpec("lms200.variant", ParameterType.CHOICE, "180/0.5", false, 0, 0, false,
                List.of("180/1", "180/0.5", "100/1"), "");
        assertThat(v.validate("180/0.5")).isNull();
        assertThat(v.validate("90/1")).contains("180/1, 180/0.5, 100/1");
    }

    @Test
    void booleansAreTrueOrFalse() {
        ParameterSpec b = new ParameterSpec("x.flag", ParameterType.BOOLEAN, "false", false, 0, 0, false, List.of(), "");
        assertThat(b.validate("TRUE")).isNull();
        assertThat(b.validate("yes")).contains("true or false");
    }

    @Test
    void aPathMustNotBeEmptyOrHoldANulCharacter() {
        ParameterSpec p = new ParameterSpec("x.file", ParameterType.PATH, null, true, 0, 0, false, List.of(), "the file");
        assertThat(p.validate("recordings/run.mcap")).isNull();
        assertThat(p.validate("  ")).isEqualTo("x.file is empty: expected a path (the file)");
        assertThat(p.validate("a\0b")).contains("x.file=a\0b is not a valid path");
    }

    @Test
    void aRequiredParameterCannotHaveADefault() {
        assertThatThrownBy(() -> new ParameterSpec("x.y", ParameterType.STRING, "a", true, 0, 0, false, List.of(), ""))
                .isInstanceOf(IllegalArgumentException.class);
    }
}
