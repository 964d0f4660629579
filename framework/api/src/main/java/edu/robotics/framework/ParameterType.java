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
    /**
     * A file or directory. A relative value written in a configuration file is resolved against that
     * file's directory (so the file runs the same from any working directory); an absolute one is kept
     * as it is. Read with {@link Parameters#path} (or as text with {@link Parameters#string}).
     */
    PATH
}
