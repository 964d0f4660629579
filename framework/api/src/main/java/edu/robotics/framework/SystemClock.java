package edu.robotics.framework;

/** The production clock: {@link System#nanoTime()} with a wall-clock anchor taken once. */
final class SystemClock implements Clock {
    static final SystemClock INSTANCE = new SystemClock();

    private final long epochOffset;

    private SystemClock() {
        long wall = System.currentTimeMillis() * 1_000_000L;
        epochOffset = wall - System.nanoTime();
    }

    @Override
    public long nanos() {
        return System.nanoTime();
    }

    @Override
    public long epochOffsetNanos() {
        return epochOffset;
    }

    @Override
    public String toString() {
        return "system clock";
    }
}
