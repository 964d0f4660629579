package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.ISensor;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ModuleState;
import edu.robotics.framework.SensorSchedule;
import edu.robotics.framework.runtime.fixtures.CountingSensor;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;

/**
 * An {@link Error} thrown by a module's callback (out of memory, a stack overflow, an assertion) is
 * the module's failure, not the system's: the module is marked FAILED at once, without restarts,
 * and the rest runs on. On the manual clock: the errors are thrown by the modules, not provoked.
 */
class ErrorContainmentTest {

    /** A 10 Hz sensor whose third sense() throws the given error. */
    public static final class ErrorInSense implements ISensor {
        private final Error error;
        int senses;

        ErrorInSense(Error error) {
            this.error = error;
        }

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.atRate(10);
        }

        @Override
        public void sense() {
            if (++senses == 3) {
                throw error;
            }
        }
    }

    /** An adviser whose second advise() runs out of memory. */
    public static final class ErrorInAdvise implements IAdviser {
        int calls;

        @Override
        public void configure(ModuleContext context) {
        }

        @Override
        public Plan advise(AdviserContext context) {
            if (++calls == 2) {
                throw new OutOfMemoryError("Java heap space (thrown by the test adviser)");
            }
            return Plan.none();
        }
    }

    /** A sensor whose configure() runs out of memory. */
    public static final class ErrorInConfigure implements ISensor {
        @Override
        public void configure(ModuleContext context) {
            throw new OutOfMemoryError("Java heap space (thrown by the test sensor)");
        }

        @Override
        public SensorSchedule schedule() {
            return SensorSchedule.atRate(10);
        }

        @Override
        public void sense() {
        }
    }

    @Test
    void anOutOfMemoryErrorInSenseMarksTheSensorFailedAndTheOthersRunOn() throws Exception {
        ErrorInSense failing = new ErrorInSense(new OutOfMemoryError("Java heap space (thrown by the test sensor)"));
        CountingSensor healthy = new CountingSensor();
        try (TestSystem sys = TestSystem.builder().sensor(failing).sensor(healthy).build()) {
            sys.advance(Duration.ofSeconds(1));
            ModuleView v = sys.module("ErrorInSense");
            assertThat(v.state()).isEqualTo(ModuleState.FAILED);
            assertThat(v.restarts()).as("an Error is not retried").isZero();
            assertThat(v.lastError()).contains("OutOfMemoryError");
            assertThat(failing.senses).isEqualTo(3);
            assertThat(healthy.senseTimes).hasSize(10);
            assertThat(sys.system().isRunning()).isTrue();
        }
    }

    @Test
    void aStackOverflowOrAnAssertionInSenseFailsOnlyThatSensor() throws Exception {
        for (Error e : List.<Error>of(new StackOverflowError(), new AssertionError("invariant broken"))) {
            ErrorInSense failing = new ErrorInSense(e);
            CountingSensor healthy = new CountingSensor();
            try (TestSystem sys = TestSystem.builder().sensor(failing).sensor(healthy).build()) {
                sys.advance(Duration.ofSeconds(1));
                assertThat(sys.module("ErrorInSense").state()).as(e.toString()).isEqualTo(ModuleState.FAILED);
                assertThat(healthy.senseTimes).hasSize(10);
            }
        }
    }

    @Test
    void anOutOfMemoryErrorInAdviseMarksTheAdviserFailedAndTheControlLoopRunsOn() throws Exception {
        ErrorInAdvise failing = new ErrorInAdvise();
        try (TestSystem sys = TestSystem.builder().adviser(failing).build()) {
            sys.advance(Duration.ofSeconds(1));
            assertThat(sys.module("ErrorInAdvise").state()).isEqualTo(ModuleState.FAILED);
            assertThat(failing.calls).isEqualTo(2);
            long cycles = sys.system().controlLoop().cycles();
            sys.advance(Duration.ofSeconds(1));
            assertThat(sys.system().controlLoop().cycles()).isEqualTo(cycles + 10);
        }
    }

    @Test
    void anInjectedModuleRunningOutOfMemoryInConfigureIsRefusedAndTheSystemIsAsItWas() throws Exception {
        CountingSensor healthy = new CountingSensor();
        try (TestSystem sys = TestSystem.builder().sensor(healthy).build()) {
            List<String> before = sys.system().modules().stream().map(ModuleView::name).toList();
            ModuleSpec spec = new ModuleSpec(ModuleType.SENSOR, "ErrorInConfigure", new ErrorInConfigure(),
                    "injected from test", Optional.empty());
            assertThatThrownBy(() -> sys.system().inject(spec, List.of())).isInstanceOf(ModuleChangeException.class)
                    .hasMessageContaining("OutOfMemoryError");
            assertThat(sys.system().modules().stream().map(ModuleView::name).toList()).isEqualTo(before);
            sys.advance(Duration.ofSeconds(1));
            assertThat(healthy.senseTimes).hasSize(10);
        }
    }
}
