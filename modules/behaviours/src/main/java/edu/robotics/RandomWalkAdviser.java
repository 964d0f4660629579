package edu.robotics;

import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.data.BaseState;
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
    private boolean reactOnScans;
    private Task forwardLeg;
    private Task escape;
    private long lastBumpNanos = Long.MIN_VALUE;
    private long stallEscapeNanos;
    /** Post time of the first of the current run of stalled base states; MIN_VALUE when not stalled. */
    private long stalledSinceNanos = Long.MIN_VALUE;
    /** The key that must have been posted before it moves (null: none); cleared once it has. */
    private String waitFor;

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
        p.bool("react_on_scans", true, "look for an obstacle ahead as soon as a laser scan or sonar reading is"
                + " posted (a control cycle per scan; the reaction then waits for no periodic cycle), not only at the"
                + " control loop's rate");
        p.optionalInteger("seed", Long.MIN_VALUE, Long.MAX_VALUE, "random seed, for repeatable runs");
        p.realAbove("stall_escape_s", 1, 0, 60, "wheels reported stalled this long (pushing against something the"
                + " bumpers do not cover, e.g. a chair leg at the side) back up and turn away like a bumper press, s");
        p.string("wait_for", null, "a space key (e.g. localiser/pose): stand still until something has been posted"
                + " there (default: start at once)");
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
        reactOnScans = p.bool("react_on_scans");
        stallEscapeNanos = Math.round(p.real("stall_escape_s") * 1e9);
        waitFor = p.optionalString("wait_for").filter(k -> !k.isBlank()).orElse(null);
        random = p.optionalInteger("seed").isPresent() ? new Random(p.optionalInteger("seed").getAsLong()) : new Random();
    }

    @Override
    public Set<Key<?>> watchedKeys() {
        // the bumpers always: a bump is answered at once. The range sensors too by default, so an
        // obstacle that ends a forward leg is seen in the cycle its scan triggers rather than up to a
        // control period later (100 ms at 10 Hz, the whole of the scan-to-command latency otherwise).
        return reactOnScans ? Set.of(BumperState.KEY, LaserRangeScanData.KEY, SonarReadings.KEY) : Set.of(BumperState.KEY);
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
        Plan unstall = stallEscape(ctx, now, escaping);
        if (unstall != null) {
            return unstall;
        }
        if (waitFor != null) {
            // a localiser's map starts where the robot is at its first scan: moving before it would put the
            // odometry's error of that motion (5 % of a turn) into the map frame for the whole run
            if (ctx.space().latestWithPrefix(waitFor).stream().noneMatch(p -> p.key().name().equals(waitFor))) {
                return Plan.none();
            }
            context.logger().info("{} posted: starting to wander", waitFor);
            waitFor = null;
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

    /**
     * Backs away when the base has reported its wheels stalled for {@code stall_escape_s}: the P3AT sets its
     * stall bits when the motors push without turning the wheels freely, which also happens against
     * something no bumper touches (a thin leg at the side); without this the robot pushes there until a
     * task times out. Away from the way it was going (the wheels' reported velocity), then turning.
     */
    private Plan stallEscape(AdviserContext ctx, long now, boolean escaping) {
        Optional<Post<BaseState>> base = ctx.space().latest(BaseState.KEY);
        if (escaping || base.isEmpty() || now - base.get().timeNanos() >= freshness) {
            stalledSinceNanos = Long.MIN_VALUE;
            return null;
        }
        BaseState s = base.get().value();
        if (!s.leftStalled() && !s.rightStalled()) {
            stalledSinceNanos = Long.MIN_VALUE;
            return null;
        }
        if (stalledSinceNanos == Long.MIN_VALUE) {
            stalledSinceNanos = base.get().timeNanos();
        }
        if (base.get().timeNanos() - stalledSinceNanos < stallEscapeNanos) {
            return null;
        }
        stalledSinceNanos = Long.MIN_VALUE;
        double back = s.velocityMmS() < 0 ? 150 : -150;
        double turn = s.turnRateRadS() > 0 ? -turnRate : s.turnRateRadS() < 0 ? turnRate : randomSign() * turnRate;
        escape = Tasks.sequence(new DriveForTask(back, 0, Duration.ofMillis(1000)),
                new DriveForTask(0, turn, seconds(minLeg, maxLeg)));
        forwardLeg = null;
        context.logger().info("wheels stalled for {} s: backing up", stallEscapeNanos / 1e9);
        return Plan.of(escapePriority, escape);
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
