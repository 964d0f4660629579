package edu.robotics.approach;

import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import java.util.function.LongFunction;

/**
 * The last step of an approach: look at the object from the approach point before marking it. Far away
 * a box seen corner-on can fit a circle (at 7 m its 40 cm face is 6-9 beams, too few to tell a corner
 * from an arc); from the standoff it is dozens of beams and the detector calls it a corner. So the
 * landmark is posted only when a detection within {@code gateM} of the object arrives after this task
 * started; if none comes within {@code lookNanos}, nothing is posted and {@link #seen()} says false
 * (the adviser then gives the object up). Runs on the executor's thread; {@link #seen()} may be read
 * from another.
 */
public final class CloseLook implements Task {
    private final Key<MapLandmark> key;
    private final LongFunction<MapLandmark> landmark;
    private final double xM;
    private final double yM;
    private final double gateM;
    private final long lookNanos;
    private long startNanos;
    private long sinceSequence;
    /** null while looking; then whether a detection confirmed the object. */
    private volatile Boolean seen;

    /**
     * @param key       where the landmark goes
     * @param landmark  the landmark, given the clock time it is posted at
     * @param xM        the object's centre in the fixed frame, m
     * @param yM        the same, y
     * @param gateM     how near a detection must be to count as this object, m
     * @param lookNanos how long to wait for one
     */
    public CloseLook(Key<MapLandmark> key, LongFunction<MapLandmark> landmark, double xM, double yM, double gateM,
                     long lookNanos) {
        if (!(gateM > 0) || lookNanos <= 0) {
            throw new IllegalArgumentException("gate and look time must be positive: " + gateM + " m, " + lookNanos
                    + " ns");
        }
        this.key = key;
        this.landmark = landmark;
        this.xM = xM;
        this.yM = yM;
        this.gateM = gateM;
        this.lookNanos = lookNanos;
    }

    @Override
    public void start(TaskContext context) {
        startNanos = context.nowNanos();
        sinceSequence = context.space().latest(MapVectors.KEY).map(Post::sequence).orElse(-1L);
        seen = null;
    }

    @Override
    public void step(TaskContext context) {
        if (seen != null) {
            return;
        }
        for (Post<MapVectors> post : context.space().newerThan(MapVectors.KEY, sinceSequence)) {
            sinceSequence = post.sequence();
            for (MapVector v : post.value().vectors()) {
                if (v.isWorld() && Math.hypot(v.xM() - xM, v.yM() - yM) <= gateM) {
                    context.space().post(key, landmark.apply(context.nowNanos()));
                    seen = Boolean.TRUE;
                    return;
                }
            }
        }
        if (context.nowNanos() - startNanos >= lookNanos) {
            seen = Boolean.FALSE;
        }
    }

    @Override
    public boolean finished(TaskContext context) {
        return seen != null;
    }

    /** Whether the object was confirmed from up close (and marked); false when it was not; null before the end. */
    public Boolean seen() {
        return seen;
    }

    @Override
    public String name() {
        return "closeLook(" + key.name() + ")";
    }
}
