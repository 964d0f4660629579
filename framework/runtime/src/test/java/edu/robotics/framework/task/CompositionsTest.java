package edu.robotics.framework.task;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.Key;
import java.time.Duration;
import java.util.List;
import org.junit.jupiter.api.Nested;
import org.junit.jupiter.api.Test;

class CompositionsTest {

    /** Steps a task until it finishes (at most 100 cycles), advancing the clock 100 ms per cycle. */
    static int runToEnd(Task t, FakeTaskContext ctx) throws Exception {
        t.start(ctx);
        int cycles = 0;
        do {
            t.step(ctx);
            cycles++;
            ctx.clock.advance(Duration.ofMillis(100));
        } while (!t.finished(ctx) && cycles < 100);
        t.end(ctx, false);
        return cycles;
    }

    @Nested
    class Sequential implements CompositionContract {
        @Override
        public Task compose(Task... children) {
            return new SequentialTask(children);
        }

        @Test
        void runsChildrenInOrderStartingTheNextAsSoonAsOneEnds() throws Exception {
            List<String> log = RecordingTask.newLog();
            Task t = new SequentialTask(new RecordingTask("a", 2, log), new RecordingTask("b", 1, log));
            runToEnd(t, new FakeTaskContext());
            assertThat(log).containsExactly("a.start", "a.step", "a.step", "a.end", "b.start", "b.step", "b.end");
        }
    }

    @Nested
    class Parallel implements CompositionContract {
        @Override
        public Task compose(Task... children) {
            return new ParallelTask(children);
        }

        @Test
        void finishesWhenTheSlowestChildDoes() throws Exception {
            List<String> log = RecordingTask.newLog();
            RecordingTask fast = new RecordingTask("fast", 1, log);
            RecordingTask slow = new RecordingTask("slow", 3, log);
            assertThat(runToEnd(new ParallelTask(fast, slow), new FakeTaskContext())).isEqualTo(3);
            assertThat(fast.endedInterrupted).isFalse();
            assertThat(slow.endedInterrupted).isFalse();
            assertThat(fast.steps).isEqualTo(1);
        }
    }

    @Nested
    class Race implements CompositionContract {
        @Override
        public Task compose(Task... children) {
            return new RaceTask(children);
        }

        @Test
        void theFirstToFinishWinsAndTheOthersAreInterrupted() throws Exception {
            List<String> log = RecordingTask.newLog();
            RecordingTask fast = new RecordingTask("fast", 2, log);
            RecordingTask slow = new RecordingTask("slow", 5, log);
            RaceTask race = new RaceTask(slow, fast);
            assertThat(runToEnd(race, new FakeTaskContext())).isEqualTo(2);
            assertThat(race.winnerIndex()).isEqualTo(1);
            assertThat(fast.endedInterrupted).isFalse();
            assertThat(slow.endedInterrupted).isTrue();
        }
    }

    @Nested
    class Deadline implements CompositionContract {
        @Override
        public Task compose(Task... children) {
            Task[] rest = new Task[children.length - 1];
            System.arraycopy(children, 1, rest, 0, rest.length);
            return new DeadlineTask(children[0], rest);
        }

        @Test
        void endsWithTheDeadlineTaskInterruptingTheRest() throws Exception {
            List<String> log = RecordingTask.newLog();
            RecordingTask deadline = new RecordingTask("deadline", 2, log);
            RecordingTask other = new RecordingTask("other", 10, log);
            assertThat(runToEnd(new DeadlineTask(deadline, other), new FakeTaskContext())).isEqualTo(2);
            assertThat(other.endedInterrupted).isTrue();
            assertThat(deadline.endedInterrupted).isFalse();
        }
    }

    @Test
    void withTimeoutEndsALongTaskAfterTheTimeout() throws Exception {
        List<String> log = RecordingTask.newLog();
        RecordingTask forever = new RecordingTask("forever", Integer.MAX_VALUE, log);
        int cycles = runToEnd(forever.withTimeout(Duration.ofMillis(450)), new FakeTaskContext());
        // cycles at 0, 100, ..., 500 ms: the first at or after 450 ms is the sixth
        assertThat(cycles).isEqualTo(6);
        assertThat(forever.endedInterrupted).isTrue();
    }

    @Test
    void waitTaskFinishesAfterItsDurationOfClockTime() throws Exception {
        FakeTaskContext ctx = new FakeTaskContext();
        Task w = new WaitTask(Duration.ofMillis(250));
        w.start(ctx);
        ctx.clock.advance(Duration.ofMillis(249));
        assertThat(w.finished(ctx)).isFalse();
        ctx.clock.advance(Duration.ofMillis(1));
        assertThat(w.finished(ctx)).isTrue();
    }

    @Test
    void postTaskPostsItsValueWhenItStarts() throws Exception {
        Key<String> key = Key.of("test/note", String.class);
        FakeTaskContext ctx = new FakeTaskContext();
        Task post = Tasks.postComputed(key, c -> "at " + c.nowNanos());
        ctx.clock.advance(Duration.ofMillis(3));
        runToEnd(post, ctx);
        assertThat(ctx.dcs.latest(key).orElseThrow().value()).isEqualTo("at 3000000");
    }

    @Test
    void waitUntilFinishesWhenItsConditionHolds() throws Exception {
        Key<Integer> key = Key.of("test/n", Integer.class);
        FakeTaskContext ctx = new FakeTaskContext();
        Task t = Tasks.waitUntil("n >= 3", c -> c.space().latestValue(key).orElse(0) >= 3);
        t.start(ctx);
        assertThat(t.finished(ctx)).isFalse();
        ctx.dcs.post("s", key, 3);
        assertThat(t.finished(ctx)).isTrue();
    }

    @Test
    void theSameInstanceCannotAppearTwiceInAComposition() {
        List<String> log = RecordingTask.newLog();
        RecordingTask a = new RecordingTask("a", 1, log);
        assertThatThrownBy(() -> new SequentialTask(a, a)).hasMessageContaining("twice");
    }
}
