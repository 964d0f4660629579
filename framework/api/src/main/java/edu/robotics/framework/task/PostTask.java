package edu.robotics.framework.task;

import edu.robotics.framework.Key;
import java.util.Objects;
import java.util.function.Function;

/**
 * Posts a value to the collaboration space and finishes (the paper's "generate a collaboration
 * space post" task). The value may be computed when the task runs, for example from the pose.
 *
 * @param <T> the key's value type
 */
public final class PostTask<T> implements Task {
    private final Key<T> key;
    private final Function<TaskContext, T> value;

    /** Posts a fixed value. */
    public PostTask(Key<T> key, T value) {
        this(key, ctx -> value, true);
        Objects.requireNonNull(value, "value");
    }

    private PostTask(Key<T> key, Function<TaskContext, T> value, boolean unused) {
        this.key = Objects.requireNonNull(key, "key");
        this.value = Objects.requireNonNull(value, "value");
    }

    /** Posts a value computed when the task starts (for example a landmark at the robot's pose). */
    public static <T> PostTask<T> computed(Key<T> key, Function<TaskContext, T> value) {
        return new PostTask<>(key, value, true);
    }

    @Override
    public void start(TaskContext context) {
        T v = value.apply(context);
        context.space().post(key, Objects.requireNonNull(v, () -> "PostTask computed null for " + key));
    }

    @Override
    public boolean finished(TaskContext context) {
        return true;
    }

    public Key<T> key() {
        return key;
    }

    @Override
    public String name() {
        return "post(" + key.name() + ")";
    }
}
