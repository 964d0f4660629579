package edu.robotics.framework;

import java.util.Objects;

/**
 * A typed key of the collaboration space: a hierarchical name ({@code "laser/scan"}) and the type of
 * the values posted under it. Two keys are equal when name and type are equal.
 *
 * @param <T> the type of the values; should be immutable, since readers on other threads share them
 */
public final class Key<T> {
    private final String name;
    private final Class<T> type;

    private Key(String name, Class<T> type) {
        this.name = Objects.requireNonNull(name, "name");
        this.type = Objects.requireNonNull(type, "type");
        if (name.isBlank()) {
            throw new IllegalArgumentException("key name must not be blank");
        }
    }

    /** Creates a key; names use {@code /} as separator so prefix queries select a subtree. */
    public static <T> Key<T> of(String name, Class<T> type) {
        return new Key<>(name, type);
    }

    public String name() {
        return name;
    }

    public Class<T> type() {
        return type;
    }

    /** Casts a value to this key's type, failing with a message naming the key. */
    public T cast(Object value) {
        if (!type.isInstance(value)) {
            throw new ClassCastException("value for key '" + name + "' must be " + type.getName()
                    + " but is " + (value == null ? "null" : value.getClass().getName()));
        }
        return type.cast(value);
    }

    @Override
    public boolean equals(Object o) {
        return o instanceof Key<?> k && k.name.equals(name) && k.type.equals(type);
    }

    @Override
    public int hashCode() {
        return name.hashCode() * 31 + type.hashCode();
    }

    @Override
    public String toString() {
        return name + "<" + type.getSimpleName() + ">";
    }
}
