package edu.robotics.live;

import edu.robotics.framework.Key;
import edu.robotics.framework.runtime.LiveControls;
import edu.robotics.framework.runtime.ModuleView;
import java.util.ArrayList;
import java.util.List;

/**
 * Every module in one message, posted by the live server every second under {@code live/modules}
 * (so it is recorded and is a live channel): what the {@code modules} service answers, for a viewer's
 * table panel and a plot of module rates.
 *
 * @param modules       one row per module, in start order
 * @param controlRateHz the control loop's configured rate
 * @param timeNanos     clock time of this table
 */
public record ModuleTable(List<Row> modules, double controlRateHz, long timeNanos) {

    /** The key it is posted under. */
    public static final Key<ModuleTable> KEY = Key.of("live/modules", ModuleTable.class);

    /**
     * One module.
     *
     * @param name      instance name
     * @param type      {@code ISensor}, {@code IAdviser}, ...
     * @param state     lifecycle state
     * @param enabled   false for an adviser switched off at run time
     * @param rateHz    recent callback rate (sense rate for sensors)
     * @param callbacks callbacks run
     * @param failures  callbacks that threw
     * @param restarts  restarts after failures
     * @param tasks     the tasks an adviser has running, comma-separated
     * @param lastError the last failure, or ""
     */
    public record Row(String name, String type, String state, boolean enabled, double rateHz, long callbacks,
                      long failures, long restarts, String tasks, String lastError) {
    }

    public ModuleTable {
        modules = List.copyOf(modules);
    }

    /** The table of a running system now. */
    static ModuleTable of(LiveControls controls, long timeNanos) {
        List<Row> rows = new ArrayList<>();
        for (LiveControls.ModuleStatus s : controls.modules()) {
            ModuleView m = s.module();
            List<String> tasks = new ArrayList<>();
            s.tasks().forEach(t -> tasks.add(t.name()));
            rows.add(new Row(m.name(), m.type().configName(), m.state().name(), s.enabled(),
                    Math.round(m.rateHz() * 1000) / 1000.0, m.callbacks(), m.failures(), m.restarts(),
                    String.join(", ", tasks), m.lastError()));
        }
        return new ModuleTable(rows, controls.controlRateHz(), timeNanos);
    }
}
