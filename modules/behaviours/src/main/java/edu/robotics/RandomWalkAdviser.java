package edu.robotics;

import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.BumperState;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.SonarReadings;
import edu.robotics.framework.motion.DriveForTask;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.Tasks;
import java.time.Duration;
import java.util.List;
import java.util.Optional;
import java.util.Random;
import java.util.Set;

/**
 * Random wandering (the paper's example adviser): straight legs and turns of random length, with
 * two reflexes that make it usable on a real robot: a pressed bumper backs up and turns away (at a
 * high priority, so it also frees a task of another adviser that drove into something), and an
 * obstacle ahead (sonar or laser, when present) ends a forward leg with a turn. All motion is
 * emitted as built-in drive tasks; the adviser never commands the base itself.
 */
public final class RandomWalkAdviser implements IAdviser {
    private ModuleContext context;
    private Random random;
    private double speed;
    private double turnRate;
    private double minLeg;
    private double maxLeg;
    private double obstacleMm;
    private double freshness;
    private int priority;
    private int escapePriority;
    private Task forwardLeg;
    private Task escape;
    private long lastBumpNanos = Long.MIN_VALUE;

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.realAbove("speed_mm_s", 250, 0, 2000, "forward speed of a leg, mm/s").live();
        p.realAbove("turn_rate_deg_s", 40, 0, 300, "turn rate, deg/s").live();
        p.realAbove("min_leg_s", 1, 0, 600, "shortest leg or turn, s");
        p.realAbove("max_leg_s", 4, 0, 600, "longest leg or turn, s");
        p.realAbove("obstacle_mm", 600, 0, 10_000, "an obstacle closer than this ahead ends a forward leg, mm");
        p.realAbove("sensor_max_age_s", 1, 0, 60, "sonar, laser or bumper data older than this is ignored, s");
        p.integer("priority", 1, -1000, 1000, "priority of the wandering tasks (low: anything purposeful wins)");
        p.integer("escape_priority", 100, -1000, 1000, "priority of backing away after a bumper press (high: it"
                + " interrupts any task that drove into something)");
        p.optionalInteger("seed", Long.MIN_VALUE, Long.MAX_VALUE, "random seed, for repeatable runs");
    }

    /** The speeds are live parameters: the next leg or turn uses the new value. */
    @Override
    public void parametersChanged(java.util.Set<String> keys) {
        readSpeeds(context.parameters());
    }

    private void readSpeeds(Parameters p) {
        speed = p.real("speed_mm_s");
        turnRate = Math.toRadians(p.real("turn_rate_deg_s"));
    }

    @Override
    public void configure(ModuleContext context) {
        this.context = context;
        Parameters p = context.parameters();
        readSpeeds(p);
        minLeg = p.real("min_leg_s");
        maxLeg = p.real("max_leg_s");
        if (maxLeg < minLeg) {
            throw new IllegalArgumentException("RandomWalkAdviser.max_leg_s (" + maxLeg + ") is below min_leg_s ("
                    + minLeg + ")");
        }
        obstacleMm = p.real("obstacle_mm");
        freshness = p.real("sensor_max_age_s") * 1e9;
        priority = (int) p.integer("priority");
        escapePriority = (int) p.integer("escape_priority");
        random = p.optionalInteger("seed").isPresent() ? new Random(p.optionalInteger("seed").getAsLong()) : new Random();
    }

    @Override
    public Set<Key<?>> watchedKeys() {
        return Set.of(BumperState.KEY);
    }

    @Override
    public Plan advise(AdviserContext ctx) {
        long now = ctx.nowNanos();
        Optional<Post<BumperState>> bump = ctx.space().latest(BumperState.KEY);
        boolean escaping = escape != null && ctx.activeTasks().contains(escape);
        if (!escaping && bump.isPresent() && bump.get().value().anyPressed() && now - bump.get().timeNanos() < freshness
                && bump.get().timeNanos() != lastBumpNanos) {
            lastBumpNanos = bump.get().timeNanos();
            BumperState b = bump.get().value();
            // back away from the side that was hit, then turn away from it
            double back = b.front() != 0 ? -150 : 150;
            escape = Tasks.sequence(new DriveForTask(back, 0, Duration.ofMillis(1000)),
                    new DriveForTask(0, randomSign() * turnRate, seconds(minLeg, maxLeg)));
            forwardLeg = null;
            context.logger().info("bumper pressed (front {}, rear {}): backing up", b.front(), b.rear());
            return Plan.of(escapePriority, escape);
        }
        List<Task> mine = ctx.activeTasks();
        if (!mine.isEmpty()) {
            if (forwardLeg != null && mine.contains(forwardLeg) && obstacleAhead(ctx, now)) {
                forwardLeg = null;
                return Plan.of(priority, new DriveForTask(0, randomSign() * turnRate, seconds(minLeg, maxLeg)));
            }
            return Plan.none();
        }
        if (obstacleAhead(ctx, now) || random.nextDouble() < 0.35) {
            forwardLeg = null;
            return Plan.of(priority, new DriveForTask(0, randomSign() * turnRate, seconds(minLeg, maxLeg)));
        }
        forwardLeg = new DriveForTask(speed, 0, seconds(minLeg, maxLeg));
        return Plan.of(priority, forwardLeg);
    }

    private double randomSign() {
        return random.nextBoolean() ? 1 : -1;
    }

    private Duration seconds(double min, double max) {
        return Duration.ofMillis(Math.round(1000 * (min + random.nextDouble() * (max - min))));
    }

    /** Whether sonar (front discs) or the laser (front 60 degrees) sees something within obstacle_mm. */
    private boolean obstacleAhead(AdviserContext ctx, long now) {
        Optional<Post<SonarReadings>> sonar = ctx.space().latest(SonarReadings.KEY);
        if (sonar.isPresent() && now - sonar.get().timeNanos() < freshness) {
            SonarReadings s = sonar.get().value();
            for (int i = 0; i < s.count(); i++) {
                double heading = Math.abs(s.discHeadingRad(i));
                if (heading <= Math.toRadians(31) && s.rangeMm(i) >= 0 && s.rangeMm(i) < obstacleMm) {
                    return true;
                }
            }
        }
        Optional<Post<LaserRangeScanData>> laser = ctx.space().latest(LaserRangeScanData.KEY);
        if (laser.isPresent() && now - laser.get().timeNanos() < freshness) {
            LaserRangeScanData scan = laser.get().value();
            for (int i = 0; i < scan.count(); i++) {
                if (scan.isValid(i) && Math.abs(scan.angleRad(i)) <= Math.toRadians(30) && scan.rangeMm(i) > 20
                        && scan.rangeMm(i) < obstacleMm) {
                    return true;
                }
            }
        }
        return false;
    }
}
