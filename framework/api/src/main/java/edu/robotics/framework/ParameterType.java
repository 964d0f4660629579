package edu.robotics.framework;

/** The kinds of value a configuration parameter can hold. */
public enum ParameterType {
    /** Any text; the value after {@code =} with surrounding blanks removed. */
    STRING,
    /** A decimal {@code long} (written without unit), checked against a range. */
    INTEGER,
    /** A decimal floating-point number, checked against a range. */
    REAL,
    /** {@code true} or {@code false}. */
    BOOLEAN,
    /** One of a fixed list of words. */
    CHOICE,
    /** A planar pose or mounting {@code X_MM,Y_MM,HEADING_DEG}: three finite numbers, comma-separated. */
    POSE
}
