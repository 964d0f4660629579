package edu.robotics.framework;

import java.nio.file.InvalidPathException;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.Objects;

/**
 * The declaration of one configuration parameter: its full key ({@code ObjectSensor.lambda_deg},
 * {@code lms200.port}), type, default, allowed range or choices, and a description shown in errors
 * and {@code --help}. Immutable.
 *
 * @param key          full key, {@code name.key}
 * @param type         the value type
 * @param defaultValue the default as text, or {@code null} when there is none
 * @param required     whether the configuration must give a value (no default)
 * @param min          smallest allowed value (INTEGER, REAL), inclusive
 * @param max          largest allowed value (INTEGER, REAL), inclusive
 * @param minExclusive whether {@code min} itself is excluded
 * @param choices      allowed words (CHOICE), otherwise empty
 * @param description  one sentence: what it is, with its unit
 * @param live         whether it may be set while the system runs ({@link ParameterDeclarations#live()};
 *                     since API 1.1)
 */
public record ParameterSpec(String key, ParameterType type, String defaultValue, boolean required,
                            double min, double max, boolean minExclusive, List<String> choices,
                            String description, boolean live) {

    /** A parameter that is read at configuration only (not live): the constructor of API 1.0. */
    public ParameterSpec(String key, ParameterType type, String defaultValue, boolean required, double min,
                         double max, boolean minExclusive, List<String> choices, String description) {
        this(key, type, defaultValue, required, min, max, minExclusive, choices, description, false);
    }

    public ParameterSpec {
        Objects.requireNonNull(key, "key");
        Objects.requireNonNull(type, "type");
        choices = List.copyOf(choices);
        description = description == null ? "" : description;
        if (required && defaultValue != null) {
            throw new IllegalArgumentException(key + ": a required parameter has no default");
        }
    }

    /** The same parameter, settable while the system runs. */
    public ParameterSpec asLive() {
        return new ParameterSpec(key, type, defaultValue, required, min, max, minExclusive, choices, description, true);
    }

    /** Whether the parameter may be absent and has no default (read with the {@code optional...} getters). */
    public boolean optional() {
        return !required && defaultValue == null;
    }

    /**
     * Checks a textual value; returns {@code null} when it is valid, else a message that says what
     * would be valid.
     */
    public String validate(String text) {
        String v = text.trim();
        switch (type) {
            case STRING:
                if (v.isEmpty() && required) {
                    return key + " needs a value: " + description;
                }
                return null;
            case PATH:
                if (v.isEmpty()) {
                    return key + " is empty: expected a path (" + description + ")";
                }
                try {
                    Path.of(v);
                } catch (InvalidPathException e) {
                    return key + "=" + v + " is not a valid path: " + e.getReason();
                }
                return null;
            case BOOLEAN:
                if (v.equalsIgnoreCase("true") || v.equalsIgnoreCase("false")) {
                    return null;
                }
                return key + "=" + v + " is not a boolean: expected true or false";
            case CHOICE:
                if (choices.contains(v)) {
                    return null;
                }
                return key + "=" + v + " is not one of " + String.join(", ", choices);
            case INTEGER: {
                long n;
                try {
                    n = Long.parseLong(v);
                } catch (NumberFormatException e) {
                    return key + "=" + v + " is not an integer: expected " + rangeText();
                }
                return inRange(n) ? null : key + "=" + v + " is out of range: expected " + rangeText();
            }
            case REAL: {
                double d;
                try {
                    d = Double.parseDouble(v);
                } catch (NumberFormatException e) {
                    return key + "=" + v + " is not a number: expected " + rangeText();
                }
                if (!Double.isFinite(d)) {
                    return key + "=" + v + " is not a finite number: expected " + rangeText();
                }
                return inRange(d) ? null : key + "=" + v + " is out of range: expected " + rangeText();
            }
            default:
                throw new IllegalStateException(type.toString());
        }
    }

    private boolean inRange(double d) {
        boolean lowOk = minExclusive ? d > min : d >= min;
        return lowOk && d <= max;
    }

    /**
     * A human description of the valid values, e.g. {@code "a number in (0.5, 89] (lambda, degrees)"}.
     * Integer bounds print as integers; a side with no bound (the type's extreme: {@code Long.MIN_VALUE},
     * an infinity) is left out ({@code "an integer >= 0"}, {@code "an integer"}).
     */
    public String rangeText() {
        boolean integer = type == ParameterType.INTEGER;
        String kind = integer ? "an integer" : "a number";
        boolean lowOpen = integer ? min <= Long.MIN_VALUE : min <= -Double.MAX_VALUE;
        boolean highOpen = integer ? max >= Long.MAX_VALUE : max >= Double.MAX_VALUE;
        String range;
        if (lowOpen && highOpen) {
            range = "";
        } else if (lowOpen) {
            range = " <= " + fmt(max);
        } else if (highOpen) {
            range = (minExclusive ? " > " : " >= ") + fmt(min);
        } else {
            range = " in " + (minExclusive ? "(" : "[") + fmt(min) + ", " + fmt(max) + "]";
        }
        return kind + range + (description.isEmpty() ? "" : " (" + description + ")");
    }

    private String fmt(double d) {
        if (type == ParameterType.INTEGER) {
            return Long.toString((long) d); // an integer bound is a long held in a double: print it as one
        }
        if (d == Math.rint(d) && Math.abs(d) < 1e15) {
            return Long.toString((long) d);
        }
        return String.format(Locale.ROOT, "%s", d);
    }
}
