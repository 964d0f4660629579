package edu.robotics.framework;

import java.time.Duration;
import java.util.List;
import java.util.Objects;

/**
 * How the runtime drives an {@link ISensor}. Passive sensors run on framework threads at a rate,
 * whenever their source raises the {@link ModuleContext#sensorSignal() signal}, or whenever a key
 * they read is posted; active sensors run only when a task asks ({@link #onRequest()}).
 */
public final class SensorSchedule {

    /** The kinds of schedule. */
    public enum Kind {
        /** Passive: {@link ISensor#sense()} every period. */
        RATE,
        /** Passive: whenever the module's sensor signal is raised (a driver delivered data). */
        SIGNAL,
        /** Passive: whenever one of the keys is posted (a virtual sensor such as ObjectSensor). */
        POST,
        /** Active: only when a task requests a reading. */
        REQUEST
    }

    private final Kind kind;
    private final Duration period;
    private final List<Key<?>> keys;

    private SensorSchedule(Kind kind, Duration period, List<Key<?>> keys) {
        this.kind = kind;
        this.period = period;
        this.keys = keys;
    }

    /** Passive, at a fixed rate in hertz. */
    public static SensorSchedule atRate(double hertz) {
        if (!(hertz > 0) || hertz > 10_000) {
            throw new IllegalArgumentException("rate must be in (0, 10000] Hz: " + hertz);
        }
        return new SensorSchedule(Kind.RATE, Duration.ofNanos(Math.round(1e9 / hertz)), List.of());
    }

    /** Passive, with a fixed period. */
    public static SensorSchedule every(Duration period) {
        Objects.requireNonNull(period, "period");
        if (period.isNegative() || period.isZero()) {
            throw new IllegalArgumentException("period must be positive: " + period);
        }
        return new SensorSchedule(Kind.RATE, period, List.of());
    }

    /** Passive, whenever the source raises the sensor signal. */
    public static SensorSchedule onSignal() {
        return new SensorSchedule(Kind.SIGNAL, null, List.of());
    }

    /** Passive, whenever one of these keys is posted (several posts before the call coalesce). */
    public static SensorSchedule onPost(Key<?>... keys) {
        if (keys.length == 0) {
            throw new IllegalArgumentException("name at least one key");
        }
        return new SensorSchedule(Kind.POST, null, List.of(keys));
    }

    /** Active: only on request from a task. */
    public static SensorSchedule onRequest() {
        return new SensorSchedule(Kind.REQUEST, null, List.of());
    }

    public Kind kind() {
        return kind;
    }

    /** The period of a {@link Kind#RATE} schedule, else {@code null}. */
    public Duration period() {
        return period;
    }

    /** The keys of a {@link Kind#POST} schedule, else empty. */
    public List<Key<?>> keys() {
        return keys;
    }

    public boolean isPassive() {
        return kind != Kind.REQUEST;
    }

    @Override
    public String toString() {
        return switch (kind) {
            case RATE -> "every " + period.toNanos() / 1e6 + " ms";
            case SIGNAL -> "on source data";
            case POST -> "on post of " + keys;
            case REQUEST -> "on request (active)";
        };
    }
}
