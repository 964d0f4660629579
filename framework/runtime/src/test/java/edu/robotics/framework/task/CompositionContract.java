package edu.robotics.framework.task;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Resource;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Behaviour every task composition shares (the idea of WPILib's SingleCompositionTestBase):
 * implemented by one test class per composition type.
 */
interface CompositionContract {
    Resource R1 = new Resource("r1");
    Resource R2 = new Resource("r2");

    /** The composition under test over these children. */
    Task compose(Task... children);

    @Test
    default void requirementsAreTheUnionOfTheChildren() {
        List<String> log = RecordingTask.newLog();
        Task t = compose(new RecordingTask("a", 1, log, R1), new RecordingTask("b", 1, log, R2));
        assertThat(t.requirements()).containsExactlyInAnyOrder(R1, R2);
    }

    @Test
    default void interruptingEndsEveryStartedChildOnceAsInterrupted() throws Exception {
        List<String> log = RecordingTask.newLog();
        RecordingTask a = new RecordingTask("a", 1000, log);
        RecordingTask b = new RecordingTask("b", 1000, log);
        Task t = compose(a, b);
        FakeTaskContext ctx = new FakeTaskContext();
        t.start(ctx);
        t.step(ctx);
        t.end(ctx, true);
        for (RecordingTask child : List.of(a, b)) {
            if (child.starts > 0) {
                assertThat(child.ends).as(child.label + " ends").isEqualTo(1);
                assertThat(child.endedInterrupted).isTrue();
            } else {
                assertThat(child.ends).isZero();
            }
        }
        assertThat(a.starts).isEqualTo(1);
    }

    @Test
    default void aCompositionOfInstantTasksFinishesAndEndsEachChildNormally() throws Exception {
        List<String> log = RecordingTask.newLog();
        RecordingTask a = new RecordingTask("a", 1, log);
        RecordingTask b = new RecordingTask("b", 1, log);
        Task t = compose(a, b);
        FakeTaskContext ctx = new FakeTaskContext();
        t.start(ctx);
        int cycles = 0;
        while (!t.finished(ctx) && cycles++ < 10) {
            t.step(ctx);
        }
        assertThat(t.finished(ctx)).isTrue();
        t.end(ctx, false);
        for (RecordingTask child : List.of(a, b)) {
            if (child.starts > 0) {
                assertThat(child.ends).isEqualTo(1);
                assertThat(child.endedInterrupted).isFalse();
            }
        }
    }

    @Test
    default void canRunAgainAfterItEnded() throws Exception {
        List<String> log = RecordingTask.newLog();
        RecordingTask a = new RecordingTask("a", 2, log);
        Task t = compose(a);
        FakeTaskContext ctx = new FakeTaskContext();
        for (int round = 0; round < 2; round++) {
            t.start(ctx);
            int cycles = 0;
            while (!t.finished(ctx) && cycles++ < 10) {
                t.step(ctx);
            }
            t.end(ctx, false);
        }
        assertThat(a.starts).isEqualTo(2);
        assertThat(a.ends).isEqualTo(2);
    }
}
