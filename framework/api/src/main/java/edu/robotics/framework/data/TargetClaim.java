package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * A robot's statement that it is on its way to an object (or has stopped being so), so that other
 * robots sharing the space leave the object to it. World frame of the space it is posted in, metres.
 * ObjectAdvisor posts one under {@link #KEY} when it sets off and again, inactive, when the approach
 * ends. Which of two robots claiming the same object goes is decided by {@link #precedes}, from the
 * claims alone: both robots reach the same verdict without comparing their clocks. Immutable.
 *
 * @param xM        object centre x, m
 * @param yM        object centre y, m
 * @param radiusM   object radius, m
 * @param distanceM the claimant's distance to the object's centre when it claimed it, m
 * @param active    whether the approach is still on
 * @param ticket    a random number drawn for the claim: between two claims from the same distance the
 *                  smaller ticket goes, so two robots never both give way for ever
 */
public record TargetClaim(double xM, double yM, double radiusM, double distanceM, boolean active, long ticket) {

    /** Each robot's one claim: its current approach. */
    public static final Key<TargetClaim> KEY = Key.of("claims/target", TargetClaim.class);

    public TargetClaim {
        if (!Double.isFinite(xM) || !Double.isFinite(yM) || !Double.isFinite(radiusM) || !Double.isFinite(distanceM)
                || radiusM < 0 || distanceM < 0) {
            throw new IllegalArgumentException("claim needs finite coordinates and a radius and distance >= 0: "
                    + xM + ", " + yM + ", r " + radiusM + ", d " + distanceM);
        }
    }

    /** Whether this claim is on an object within {@code toleranceM} of (x, y), metres. */
    public boolean isNear(double x, double y, double toleranceM) {
        return Math.hypot(xM - x, yM - y) <= toleranceM;
    }

    /**
     * Whether this claim wins over {@code other} on the same object: the robot that was nearer when
     * it claimed goes; from the same distance, the smaller ticket.
     */
    public boolean precedes(TargetClaim other) {
        return distanceM < other.distanceM || distanceM == other.distanceM && ticket < other.ticket;
    }

    /** The same claim, no longer active (the approach ended). */
    public TargetClaim ended() {
        return new TargetClaim(xM, yM, radiusM, distanceM, false, ticket);
    }
}
