package edu.robotics.detect;

/**
 * What the detector concluded about one segment: the first check that failed names the verdict
 * (the order of the checks is in {@link CylinderDetector}). For plots, debugging and tests.
 */
public enum SegmentVerdict {
    /** Fewer valid points than {@link DetectorSettings#minPoints()}. */
    TOO_FEW_POINTS,
    /** The chord from first to last point is outside the gate derived from the radius bounds. */
    CHORD_OUT_OF_RANGE,
    /** The algebraic fit was singular or gave a negative squared radius. */
    FIT_FAILED,
    /**
     * The fitted radius is outside the configured bounds, or the silhouette (the beams on it) bounds
     * the radius outside them: a thin pole, a chair leg, a pillar.
     */
    RADIUS_OUT_OF_RANGE,
    /** The RMS distance of the points from the circle is above the residual bound. */
    RESIDUAL_TOO_LARGE,
    /** The arc is not convex towards the sensor: the centre is not behind the points, inside their bearings. */
    NOT_CONVEX,
    /**
     * A straight line fits about as well as the circle, or within twice the range noise (wall
     * pieces, grazing walls).
     */
    LINE_LIKE,
    /**
     * Two straight pieces meeting at one reading fit about as well as the circle: a box corner, or a
     * board's end with its edge (three points on a right angle lie on a circle, so the fit alone
     * cannot tell).
     */
    CORNER_LIKE,
    /**
     * A closer object or the edge of the field of view hides part of it (the fitted silhouette
     * extends past the visible end on that side) and too little of it is seen to report it, or
     * partly hidden cylinders are not reported ({@link DetectorSettings#acceptOccluded()}).
     */
    OCCLUDED,
    /**
     * Accepted as a circle, but it overlaps a cylinder fitted to more readings: two pieces of one
     * cylinder (split by a stray reading or a closer object); only the larger is reported.
     */
    DUPLICATE,
    /** Accepted: reported as a cylinder (fully visible, or partly hidden and flagged so). */
    CYLINDER
}
