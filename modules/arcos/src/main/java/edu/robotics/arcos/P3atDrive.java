package edu.robotics.arcos;

import edu.robotics.framework.Clock;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveLimits;
import java.util.concurrent.atomic.AtomicReference;

/**
 * The P3AT's {@link DriveActuator}: tasks call it on the executor thread; it only records the
 * newest command as an immutable snapshot and wakes the link's thread, which turns it into VEL/RVEL
 * at once. It never blocks and never touches the link. The link's thread stops the robot by itself
 * when commands stop arriving (the client-side command timeout). Thread-safe.
 */
public final class P3atDrive implements DriveActuator {
    private final Clock clock;
    private final AtomicReference<DriveCommand> latest = new AtomicReference<>();
    private final Runnable commanded;
    private volatile DriveLimits limits;

    /**
     * @param clock     stamps the commands
     * @param limits    the limits commands are clamped to (updated once the robot reports its own)
     * @param commanded called after every new command, on the caller's thread (it must not block):
     *                  wakes the link's thread so the command goes out now
     */
    public P3atDrive(Clock clock, DriveLimits limits, Runnable commanded) {
        this.clock = clock;
        this.limits = limits;
        this.commanded = commanded;
    }

    /**
     * Commands velocities, clamped to {@link #limits()}.
     *
     * @throws IllegalArgumentException for a non-finite value (the drive is commanded to stop first)
     */
    @Override
    public void setVelocity(double velocityMmS, double turnRateRadS) {
        if (!Double.isFinite(velocityMmS) || !Double.isFinite(turnRateRadS)) {
            stop();
            throw new IllegalArgumentException("drive command must be finite: " + velocityMmS + " mm/s, "
                    + turnRateRadS + " rad/s; stopped instead");
        }
        DriveLimits l = limits;
        latest.set(new DriveCommand(l.clampVelocity(velocityMmS), l.clampTurnRate(turnRateRadS), clock.nanos()));
        commanded.run();
    }

    @Override
    public void stop() {
        latest.set(DriveCommand.stop(clock.nanos()));
        commanded.run();
    }

    @Override
    public DriveLimits limits() {
        return limits;
    }

    /** The newest command, or null if none was ever given. */
    public DriveCommand latest() {
        return latest.get();
    }

    /** Narrows the limits (after the robot reported lower ones in its CONFIGpac). */
    void updateLimits(DriveLimits newLimits) {
        limits = newLimits;
    }
}
