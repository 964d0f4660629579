package edu.robotics.framework;

import java.util.Objects;

/**
 * Something a task needs exclusively while it runs (the drive, a gripper). The arbiter resolves
 * conflicts between tasks by their resources and priorities; a task can reach an actuator only
 * through a resource it declared.
 *
 * @param name unique name, e.g. {@code "drive"}
 */
public record Resource(String name) {

    /** The mobile base's translational and rotational velocity. */
    public static final Resource DRIVE = new Resource("drive");

    public Resource {
        Objects.requireNonNull(name, "name");
    }

    @Override
    public String toString() {
        return name;
    }
}
