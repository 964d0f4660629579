package edu.robotics.framework.data;

import edu.robotics.framework.Key;

/**
 * A module's health as the runtime sees it, posted periodically under {@code runtime/modules/<name>}.
 * Immutable.
 *
 * @param module    module instance name
 * @param type      module type ({@code ISensor}, ...)
 * @param state     lifecycle state ({@code ACTIVE}, {@code FAILED}, ...)
 * @param callbacks callbacks run so far (sense, advise, listener, ...)
 * @param failures  callbacks that threw
 * @param restarts  restarts after failures
 * @param rateHz    recent callback rate (sense rate for sensors), Hz
 * @param lastError last failure message, or {@code ""}
 * @param timeNanos clock time of this report
 */
public record ModuleHealth(String module, String type, String state, long callbacks, long failures, long restarts,
                           double rateHz, String lastError, long timeNanos) {

    public static final String PREFIX = "runtime/modules/";

    public static Key<ModuleHealth> key(String module) {
        return Key.of(PREFIX + module, ModuleHealth.class);
    }
}
