package edu.robotics;

import edu.robotics.approach.ApproachCorridor;
import edu.robotics.approach.ApproachPoint;
import edu.robotics.approach.ObjectTracker;
import edu.robotics.approach.SharedTargets;
import edu.robotics.approach.TrackedObject;
import edu.robotics.framework.AdviserContext;
import edu.robotics.framework.IAdviser;
import edu.robotics.framework.Key;
import edu.robotics.framework.ModuleContext;
import edu.robotics.framework.ParameterDeclarations;
import edu.robotics.framework.Parameters;
import edu.robotics.framework.Post;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.LaserRangeScanData;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.MapVector;
import edu.robotics.framework.data.MapVectors;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TargetClaim;
import edu.robotics.framework.fleet.Fleet;
import edu.robotics.framework.motion.DriveToPointTask;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.task.PostTask;
import edu.robotics.framework.task.Task;
import edu.robotics.framework.task.TaskContext;
import edu.robotics.framework.task.TaskState;
import edu.robotics.framework.task.Tasks;
import java.time.Duration;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Set;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.function.Function;
import org.slf4j.Logger;

/**
 * The paper's approach behaviour: watches the object vectors ObjectSensor posts, and for an object
 * in an area the robot has not visited (no {@link MapLandmark} within {@code visit_radius_m}) emits
 * a composition of built-in tasks: drive to a point {@code standoff_m} before the object's surface
 * on the line from the robot ({@link DriveToPointTask}), then post a {@code MapLandmark} under
 * {@code landmarks/<id>} marking it visited.
 *
 * <p>Objects are tracked in the world frame and chased only once confirmed (detected in
 * {@code confirm_hits} of the last {@code confirm_window} scans within {@code gate_m}), so one noisy
 * detection does not move the robot. While its approach task is proposed or running the adviser
 * proposes nothing new. An approach that is interrupted, times out or fails is retried after
 * {@code retry_delay_s}, at most {@code max_attempts} times; then the object is given up (logged).
 * A rejected proposal (the drive is held by a higher priority) is simply offered again. Laser-frame
 * vectors (no robot pose at scan time) cannot be placed in the world and are ignored.
 *
 * <p>Several robots on a shared space (MqttSpace): a landmark of any robot marks an object visited,
 * and the adviser posts a {@link TargetClaim} when it sets off and when the approach ends; an object
 * a live robot nearer to it has claimed is left to that robot, and an approach under way gives up as
 * soon as such a claim or another robot's landmark appears ({@link SharedTargets},
 * docs/shared-space.md).
 */
public final class ObjectAdvisor implements IAdviser {

    private Logger log;
    private ObjectTracker tracker;
    private double visitRadiusM;
    private double standoffMm;
    private double toleranceMm;
    private double speedMmS;
    private Parameters parameters;
    private int priority;
    private Duration timeout;
    private int maxAttempts;
    private long retryDelayNanos;
    private ApproachCorridor corridor;
    private SharedTargets shared;
    /** Tie-breakers of this robot's claims; seeded per run, so two robots do not draw the same sequence. */
    private final java.util.Random tickets = new java.util.Random();

    private long lastVectorsSequence = -1;
    private boolean reportedLaserFrame;
    private final Map<Long, Attempts> attempts = new HashMap<>();
    private Approach current;

    /** Per-object history of approach attempts. */
    private static final class Attempts {
        String landmarkId;
        int failures;
        long retryAtNanos = Long.MIN_VALUE;
        boolean abandoned;
        boolean visited;
        boolean blocked;
    }

    /** Margin on each side of the robot in the corridor check, mm. */
    private static final double CORRIDOR_MARGIN_MM = 60;
    /** A scan older than this says nothing about the way ahead. */
    private static final long SCAN_MAX_AGE_NANOS = 1_000_000_000L;
    /**
     * An object this near another robot's shared pose is that robot's body: half the diagonal of a
     * P3AT (626 x 505 mm: 0.40 m) plus the largest cylinder radius the demo detects (0.25 m).
     */
    private static final double ROBOT_CLEARANCE_M = 0.65;

    /** The approach task this adviser proposed last, whom it is for, and whether it gave way to another robot. */
    private record Approach(Task task, TrackedObject target, String landmarkId, TargetClaim claim, AtomicBoolean yielded) {
    }

    /** Cheap: everything is set up in {@link #configure}. */
    public ObjectAdvisor() {
    }

    @Override
    public void declareParameters(ParameterDeclarations p) {
        p.realAbove("visit_radius_m", 0.5, 0, 100, "an object with a landmark within this distance counts as"
                + " visited, metres");
        // 0.6 m: a P3AT's corners sweep a 0.40 m radius when it turns in place, so it can still turn away
        p.real("standoff_m", 0.6, 0, 10, "gap left between the robot's centre and the object's surface, metres");
        p.realAbove("gate_m", 0.3, 0, 10, "largest distance between detections of the same object, metres");
        p.integer("confirm_hits", 3, 1, 30, "detections needed within the confirmation window before approaching");
        p.integer("confirm_window", 5, 1, 30, "confirmation window, scans");
        p.integer("max_attempts", 3, 1, 1000, "approaches to one object before giving up on it");
        p.realAbove("retry_delay_s", 5, 0, 86_400, "wait after a failed approach before trying again, s");
        p.integer("priority", 20, -1_000_000, 1_000_000, "priority of the approach task (higher wins the drive)");
        p.realAbove("speed_mm_s", 300, 0, 5000, "cruise speed of the approach, mm/s").live();
        p.realAbove("arrival_tolerance_mm", 100, 0, 10_000, "how close to the approach point counts as arrived, mm");
        p.realAbove("timeout_s", 60, 0, 86_400, "longest one approach may take, s");
        p.bool("check_corridor", true, "approach only when the latest laser scan shows the straight way to the"
                + " approach point free (as wide as the robot); otherwise wait until the robot has moved");
        p.realAbove("robot_width_m", 0.505, 0, 10, "width of the robot for the corridor check, metres (P3AT: 0.505)");
        p.real("laser_x_mm", 160, -10_000, 10_000, "laser position forward of the robot centre, mm (for the corridor"
                + " check; as ObjectSensor.laser_x_mm)");
    }

    /** speed_mm_s is live: the next approach drives at the new speed (one under way keeps its own). */
    @Override
    public void parametersChanged(java.util.Set<String> keys) {
        speedMmS = parameters.real("speed_mm_s");
    }

    @Override
    public void configure(ModuleContext context) {
        Parameters p = context.parameters();
        int hits = (int) p.integer("confirm_hits");
        int window = (int) p.integer("confirm_window");
        if (hits > window) {
            throw new IllegalArgumentException("ObjectAdvisor.confirm_hits (" + hits + ", " + p.origin("confirm_hits")
                    + ") must not exceed ObjectAdvisor.confirm_window (" + window + ", "
                    + p.origin("confirm_window") + ")");
        }
        tracker = new ObjectTracker(p.real("gate_m"), hits, window);
        visitRadiusM = p.real("visit_radius_m");
        standoffMm = p.real("standoff_m") * 1000;
        toleranceMm = p.real("arrival_tolerance_mm");
        speedMmS = p.real("speed_mm_s");
        parameters = p;
        priority = (int) p.integer("priority");
        timeout = Duration.ofNanos(Math.round(p.real("timeout_s") * 1e9));
        maxAttempts = (int) p.integer("max_attempts");
        retryDelayNanos = Math.round(p.real("retry_delay_s") * 1e9);
        corridor = p.bool("check_corridor")
                ? new ApproachCorridor(p.real("robot_width_m") * 500 + CORRIDOR_MARGIN_MM, p.real("laser_x_mm"), 0)
                : null;
        shared = new SharedTargets(visitRadiusM);
        log = context.logger();
    }

    @Override
    public Set<Key<?>> watchedKeys() {
        return Set.of(MapVectors.KEY);
    }

    @Override
    public Plan advise(AdviserContext context) {
        ingestVectors(context.space());
        long now = context.nowNanos();
        if (current != null) {
            TaskState state = context.stateOf(current.task());
            boolean active = context.activeTasks().stream().anyMatch(t -> t == current.task());
            if (active || state == TaskState.PROPOSED || state == TaskState.COMMITTED || state == TaskState.RUNNING) {
                return Plan.none();
            }
            if (state == TaskState.REJECTED) {
                // the drive is busy with something more important: keep offering the same approach
                return Plan.of(priority, current.task(), timeout);
            }
            finish(current, state, now, context.space());
            current = null;
        }
        Pose2D robot = context.space().latestValue(Pose2D.ROBOT_POSE).orElse(null);
        if (robot == null) {
            return Plan.none();
        }
        List<MapLandmark> landmarks = landmarks(context.space());
        LaserRangeScanData scan = freshScan(context.space(), now);
        TrackedObject target = null;
        double best = Double.POSITIVE_INFINITY;
        for (TrackedObject t : tracker.confirmed()) {
            Attempts a = attempts.computeIfAbsent(t.id(), id -> new Attempts());
            if (a.abandoned || a.visited || now < a.retryAtNanos) {
                continue;
            }
            if (visited(t, landmarks)) {
                a.visited = true;
                continue;
            }
            if (shared.robotNear(context.space(), t.xM(), t.yM(), ROBOT_CLEARANCE_M).isPresent()) {
                continue; // part of another robot's body (asked again next cycle: that robot moves on)
            }
            double d = robot.distanceToMm(t.xM() * 1000, t.yM() * 1000);
            if (shared.claimToYieldTo(context.space(), SharedTargets.tentative(t.xM(), t.yM(), d / 1000)).isPresent()) {
                continue; // another robot is on its way there (asked again next cycle: it may give up or die)
            }
            if (d < best && !blocked(t, a, robot, scan)) {
                best = d;
                target = t;
            }
        }
        if (target == null) {
            return Plan.none();
        }
        current = approach(target, robot, context.space());
        return Plan.of(priority, current.task(), timeout);
    }

    /** The newest laser scan if it is recent enough to judge the way ahead, else null. */
    private LaserRangeScanData freshScan(Space view, long now) {
        if (corridor == null) {
            return null;
        }
        return view.latest(LaserRangeScanData.KEY).filter(p -> now - p.timeNanos() <= SCAN_MAX_AGE_NANOS)
                .map(Post::value).orElse(null);
    }

    /** Whether the straight way to this object's approach point is blocked in the latest scan (logged on change). */
    private boolean blocked(TrackedObject t, Attempts a, Pose2D robot, LaserRangeScanData scan) {
        if (scan == null) {
            return false;
        }
        ApproachPoint point = ApproachPoint.of(robot.xMm(), robot.yMm(), t.xM() * 1000, t.yM() * 1000,
                t.radiusM() * 1000, standoffMm, toleranceMm);
        if (point == null) {
            return false;
        }
        double obstacle = corridor.firstObstacleMm(scan, robot, point.xMm(), point.yMm());
        boolean isBlocked = !Double.isNaN(obstacle);
        if (isBlocked && !a.blocked) {
            log.info(String.format(Locale.ROOT, "the way to object %d at (%.2f, %.2f) m is blocked %.2f m ahead;"
                    + " waiting for a clear line", t.id(), t.xM(), t.yM(), obstacle / 1000));
        }
        a.blocked = isBlocked;
        return isBlocked;
    }

    private void ingestVectors(Space view) {
        for (Post<MapVectors> post : view.newerThan(MapVectors.KEY, lastVectorsSequence)) {
            lastVectorsSequence = post.sequence();
            List<MapVector> vectors = post.value().vectors();
            List<ObjectTracker.Detection> detections = new ArrayList<>(vectors.size());
            boolean laserFrame = false;
            for (MapVector v : vectors) {
                if (v.isWorld()) {
                    detections.add(new ObjectTracker.Detection(v.xM(), v.yM(), v.radiusM()));
                } else {
                    laserFrame = true;
                }
            }
            if (laserFrame && detections.isEmpty()) {
                if (!reportedLaserFrame) {
                    reportedLaserFrame = true;
                    log.warn("object vectors are in the laser frame (no robot pose at scan time): cannot place them in"
                            + " the world, ignoring them");
                }
                continue;
            }
            reportedLaserFrame = false;
            tracker.update(detections);
        }
    }

    /** This robot's landmarks and those every other robot sharing the space posted. */
    private static List<MapLandmark> landmarks(Space view) {
        List<MapLandmark> all = new ArrayList<>();
        for (Post<?> p : Fleet.latestFromAnyRobot(view, MapLandmark.PREFIX)) {
            if (p.value() instanceof MapLandmark m) {
                all.add(m);
            }
        }
        return all;
    }

    private boolean visited(TrackedObject t, List<MapLandmark> landmarks) {
        for (MapLandmark m : landmarks) {
            if (t.distanceTo(m.xM(), m.yM()) <= visitRadiusM) {
                return true;
            }
        }
        return false;
    }

    private Approach approach(TrackedObject target, Pose2D robot, Space view) {
        Attempts a = attempts.get(target.id());
        if (a.landmarkId == null) {
            a.landmarkId = freshLandmarkId(view, target.id());
        }
        String id = a.landmarkId;
        double x = target.xM();
        double y = target.yM();
        double r = target.radiusM();
        Function<TaskContext, MapLandmark> visit = ctx -> new MapLandmark(id, x, y, r, "cylinder", ctx.nowNanos());
        Task mark = PostTask.computed(MapLandmark.key(id), visit);
        ApproachPoint point = ApproachPoint.of(robot.xMm(), robot.yMm(), x * 1000, y * 1000, r * 1000, standoffMm,
                toleranceMm);
        Task go = point == null ? mark
                : Tasks.sequence(new DriveToPointTask(point.xMm(), point.yMm(), toleranceMm, speedMmS), mark);
        TargetClaim claim = new TargetClaim(x, y, r, robot.distanceToMm(x * 1000, y * 1000) / 1000, true,
                tickets.nextLong());
        view.post(TargetClaim.KEY, claim);
        AtomicBoolean yielded = new AtomicBoolean();
        // another robot may claim it from nearer, or visit it first, while this one is on its way
        Task task = Tasks.race(go, Tasks.waitUntil("another robot takes " + id, ctx -> {
            boolean taken = shared.claimToYieldTo(ctx.space(), claim).isPresent()
                    || shared.visit(ctx.space(), x, y).filter(p -> Fleet.parse(p.key().name()).isPresent()).isPresent();
            if (taken) {
                yielded.set(true);
            }
            return taken;
        }));
        log.info(String.format(Locale.ROOT, "approaching %s (%s) %s", id, target,
                point == null ? "from where the robot stands"
                        : String.format(Locale.ROOT, "via (%.0f, %.0f) mm", point.xMm(), point.yMm())));
        return new Approach(task, target, id, claim, yielded);
    }

    /** A landmark id not used in the space yet: {@code object-<n>}. */
    private static String freshLandmarkId(Space view, long trackId) {
        long n = trackId;
        while (view.latest(MapLandmark.key("object-" + n)).isPresent()) {
            n++;
        }
        return "object-" + n;
    }

    private void finish(Approach done, TaskState state, long now, Space view) {
        Attempts a = attempts.get(done.target().id());
        TargetClaim c = done.claim();
        view.post(TargetClaim.KEY, c.ended());
        if (done.yielded().get()) {
            log.info("leaving {} at ({}, {}) m to another robot", done.landmarkId(), fmt(done.target().xM()),
                    fmt(done.target().yM()));
            return;
        }
        if (state == TaskState.FINISHED) {
            a.visited = true;
            log.info("visited {} at ({}, {}) m", done.landmarkId(), fmt(done.target().xM()), fmt(done.target().yM()));
            return;
        }
        a.failures++;
        String what = state == TaskState.UNKNOWN ? "ended without a recorded outcome" : state.name().toLowerCase(Locale.ROOT);
        if (a.failures >= maxAttempts) {
            a.abandoned = true;
            log.warn("giving up on {} at ({}, {}) m: approach {} on attempt {} of {}", done.landmarkId(),
                    fmt(done.target().xM()), fmt(done.target().yM()), what, a.failures, maxAttempts);
        } else {
            a.retryAtNanos = now + retryDelayNanos;
            log.warn("approach to {} {} (attempt {} of {}); retrying in {} s", done.landmarkId(), what, a.failures,
                    maxAttempts, fmt(retryDelayNanos / 1e9));
        }
    }

    private static String fmt(double v) {
        return String.format(Locale.ROOT, "%.2f", v);
    }

    /** The object tracker, for tests and status displays. */
    ObjectTracker tracker() {
        return tracker;
    }
}
