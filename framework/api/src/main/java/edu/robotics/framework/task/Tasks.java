package edu.robotics.framework.task;

import edu.robotics.framework.Key;
import java.time.Duration;
import java.util.function.Function;
import java.util.function.Predicate;

/** Factory methods for the built-in tasks and compositions, for compact plans. */
public final class Tasks {
    private Tasks() {
    }

    public static Task sequence(Task... tasks) {
        return new SequentialTask(tasks);
    }

    public static Task parallel(Task... tasks) {
        return new ParallelTask(tasks);
    }

    public static Task race(Task... tasks) {
        return new RaceTask(tasks);
    }

    public static Task deadline(Task deadline, Task... others) {
        return new DeadlineTask(deadline, others);
    }

    public static Task waitFor(Duration d) {
        return new WaitTask(d);
    }

    public static Task waitUntil(String description, Predicate<TaskContext> condition) {
        return new WaitUntilTask(description, condition);
    }

    public static <T> Task post(Key<T> key, T value) {
        return new PostTask<>(key, value);
    }

    /** Posts a value computed when the task runs. */
    public static <T> Task postComputed(Key<T> key, Function<TaskContext, T> value) {
        return PostTask.computed(key, value);
    }

    public static Task run(String name, InstantTask.Action action) {
        return new InstantTask(name, action);
    }

    public static Task sense(String activeSensorName) {
        return new SenseTask(activeSensorName);
    }
}
