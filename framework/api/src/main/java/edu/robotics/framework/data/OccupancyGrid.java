package edu.robotics.framework.data;

import edu.robotics.framework.Key;
import java.util.Objects;

/**
 * A snapshot of a 2D occupancy map: square cells in rows, each holding the probability that it is
 * occupied in percent (0-100) or {@link #UNKNOWN}. Row 0 is the southmost, column 0 the westmost;
 * cell (column c, row r) covers {@code [originX + c * resolution, originX + (c + 1) * resolution)} in x
 * and likewise in y of {@link #frameId()}. The localiser posts its local map under {@link #KEY} every
 * few seconds, for viewers and recordings. Immutable: the cells are copied in and read per cell or as a
 * copy.
 */
public final class OccupancyGrid {

    /** Where the localiser posts its map. */
    public static final Key<OccupancyGrid> KEY = Key.of("localiser/map", OccupancyGrid.class);
    /** The value of a cell nothing was seen in. */
    public static final byte UNKNOWN = -1;

    private final String frameId;
    private final long timeNanos;
    private final double originXMm;
    private final double originYMm;
    private final double resolutionMm;
    private final int columns;
    private final int rows;
    private final byte[] cells;

    /**
     * @param frameId      the frame the grid lies in ({@code map})
     * @param timeNanos    clock time of the snapshot
     * @param originXMm    x of the south-west corner of cell (0, 0), mm
     * @param originYMm    y of that corner, mm
     * @param resolutionMm side of a cell, mm
     * @param columns      cells per row
     * @param rows         rows
     * @param cells        {@code rows * columns} values, row by row from row 0: 0-100 or {@link #UNKNOWN}
     */
    public OccupancyGrid(String frameId, long timeNanos, double originXMm, double originYMm, double resolutionMm,
                         int columns, int rows, byte[] cells) {
        this.frameId = Objects.requireNonNull(frameId, "frameId");
        if (!(resolutionMm > 0) || columns < 0 || rows < 0 || !Double.isFinite(originXMm)
                || !Double.isFinite(originYMm)) {
            throw new IllegalArgumentException("a grid needs a positive resolution, a finite origin and a size");
        }
        if (cells.length != (long) columns * rows) {
            throw new IllegalArgumentException(cells.length + " cells for " + columns + " x " + rows);
        }
        for (byte b : cells) {
            if (b != UNKNOWN && (b < 0 || b > 100)) {
                throw new IllegalArgumentException("a cell holds 0-100 or -1, not " + b);
            }
        }
        this.timeNanos = timeNanos;
        this.originXMm = originXMm;
        this.originYMm = originYMm;
        this.resolutionMm = resolutionMm;
        this.columns = columns;
        this.rows = rows;
        this.cells = cells.clone();
    }

    public String frameId() {
        return frameId;
    }

    public long timeNanos() {
        return timeNanos;
    }

    public double originXMm() {
        return originXMm;
    }

    public double originYMm() {
        return originYMm;
    }

    public double resolutionMm() {
        return resolutionMm;
    }

    public int columns() {
        return columns;
    }

    public int rows() {
        return rows;
    }

    /** The value of cell (column, row): 0-100 or {@link #UNKNOWN}. */
    public byte cell(int column, int row) {
        return cells[row * columns + column];
    }

    /** A copy of every cell, row by row. */
    public byte[] cells() {
        return cells.clone();
    }

    @Override
    public String toString() {
        return "OccupancyGrid[" + frameId + ", " + columns + " x " + rows + " cells of " + resolutionMm + " mm at ("
                + originXMm + ", " + originYMm + ") mm]";
    }
}
