package edu.robotics.approach;

import edu.robotics.framework.Post;
import edu.robotics.framework.Space;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.data.Pose2D;
import edu.robotics.framework.data.TargetClaim;
import edu.robotics.framework.fleet.Fleet;
import java.util.Optional;

/**
 * What the other robots sharing the space have done or are doing about an object: visited it (a
 * landmark of any robot near it) or set off towards it (a live robot's active {@link TargetClaim}
 * near it that goes first). Two robots mean the same object when the positions they give for it,
 * in the shared frame, are within the identity radius (ObjectAdvisor's {@code visit_radius_m}): the
 * robots' frames agree only as well as their odometry, so the radius must exceed the drift between
 * them and stay under half the spacing of the objects. An object next to another robot's shared pose
 * is that robot ({@link #robotNear}). On a space that is not shared there is no
 * other robot and both queries see only this robot's own landmarks. Stateless.
 */
public final class SharedTargets {
    private final double identityRadiusM;

    /** @param identityRadiusM positions within this distance are the same object, metres */
    public SharedTargets(double identityRadiusM) {
        this.identityRadiusM = identityRadiusM;
    }

    /** A claim this robot has not made yet, from {@code distanceM}: it loses every tie. */
    public static TargetClaim tentative(double xM, double yM, double distanceM) {
        return new TargetClaim(xM, yM, 0, distanceM, true, Long.MAX_VALUE);
    }

    /** The landmark, this robot's or another's, that marks the object at (x, y) visited. */
    public Optional<Post<MapLandmark>> visit(Space space, double xM, double yM) {
        return Fleet.landmarkNear(space, xM, yM, identityRadiusM);
    }

    /**
     * Another robot whose last shared pose ({@code robot/pose}) is within {@code clearanceM} of (x, y):
     * robots see each other in their lasers, and the corner of a robot's body can look like a
     * cylinder; such an object is that robot, not a target. Any robot's last pose counts, also a
     * stale or offline one's: a robot that stopped talking still stands where it last said it was.
     */
    public Optional<String> robotNear(Space space, double xM, double yM, double clearanceM) {
        for (Post<?> p : space.latestWithPrefix(Fleet.PREFIX)) {
            Optional<Fleet.RemoteName> name = Fleet.parse(p.key().name());
            if (name.isPresent() && name.get().keyName().equals(Pose2D.ROBOT_POSE.name())
                    && p.value() instanceof Pose2D pose
                    && Math.hypot(pose.xMm() / 1000 - xM, pose.yMm() / 1000 - yM) <= clearanceM) {
                return Optional.of(name.get().robot());
            }
        }
        return Optional.empty();
    }

    /**
     * Another live robot's active claim on the object at (x, y) that this robot's claim {@code ours}
     * must give way to ({@link TargetClaim#precedes}). Before claiming, ask with
     * {@link #tentative}: it gives way to any claim from as near. Claims of stale or offline robots do
     * not count: a robot that died on its way leaves the object to the others.
     */
    public Optional<Post<TargetClaim>> claimToYieldTo(Space space, TargetClaim ours) {
        double xM = ours.xM();
        double yM = ours.yM();
        for (Post<?> p : space.latestWithPrefix(Fleet.PREFIX)) {
            Optional<Fleet.RemoteName> name = Fleet.parse(p.key().name());
            if (name.isEmpty() || !name.get().keyName().equals(TargetClaim.KEY.name())
                    || !(p.value() instanceof TargetClaim claim)) {
                continue;
            }
            if (claim.active() && claim.isNear(xM, yM, identityRadiusM) && claim.precedes(ours)
                    && Fleet.isLive(space, name.get().robot())) {
                @SuppressWarnings("unchecked")
                Post<TargetClaim> typed = (Post<TargetClaim>) p;
                return Optional.of(typed);
            }
        }
        return Optional.empty();
    }
}
