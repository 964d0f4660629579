package edu.robotics.framework.runtime.injection;

import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.AbandonedModule;
import edu.robotics.framework.runtime.ModuleType;
import edu.robotics.framework.runtime.ModuleView;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * Module snapshots in a reply header: {@code modules=N}, then for each module {@code I} (from 1)
 * the fields {@code module.I.name}, {@code .type}, {@code .class}, {@code .state}, {@code .rate_hz},
 * {@code .callbacks}, {@code .failures}, {@code .restarts}, {@code .last_error} (at most 1000 characters),
 * {@code .origin}, when measured {@code .cpu_percent} (the module's CPU share over the last status
 * interval, percent of one core; absent from older servers' replies, read as unknown) and, once per
 * thread the module started itself, {@code .thread}. A list reply also
 * carries {@code abandoned=N} and for each abandoned module {@code J} (from 1) {@code abandoned.J.name},
 * {@code .class}, {@code .origin}, {@code .activity} and {@code .stuck_ms}.
 */
public final class ModuleListing {
    /** A longer last error is cut here, so a listing stays well within a reply frame. */
    static final int MAX_ERROR_CHARS = 1000;
    private ModuleListing() {
    }

    /** Appends {@code modules} to a reply. */
    public static Header.Builder write(Header.Builder b, List<ModuleView> modules) {
        b.add("modules", modules.size());
        int i = 1;
        for (ModuleView m : modules) {
            String p = "module." + i++ + ".";
            b.add(p + "name", m.name());
            b.add(p + "type", m.type().configName());
            b.add(p + "class", m.className());
            b.add(p + "state", m.state().name());
            b.add(p + "rate_hz", String.format(Locale.ROOT, "%.3f", m.rateHz()));
            b.add(p + "callbacks", m.callbacks());
            b.add(p + "failures", m.failures());
            b.add(p + "restarts", m.restarts());
            b.add(p + "last_error", abbreviate(m.lastError()));
            b.add(p + "origin", m.origin());
            if (!Double.isNaN(m.cpuPercent())) {
                b.add(p + "cpu_percent", String.format(Locale.ROOT, "%.2f", m.cpuPercent()));
            }
            for (String t : m.threads()) {
                b.add(p + "thread", abbreviate(t));
            }
        }
        return b;
    }

    /** Appends the abandoned modules to a list reply. */
    public static Header.Builder writeAbandoned(Header.Builder b, List<AbandonedModule> abandoned) {
        b.add("abandoned", abandoned.size());
        int i = 1;
        for (AbandonedModule a : abandoned) {
            String p = "abandoned." + i++ + ".";
            b.add(p + "name", a.name());
            b.add(p + "class", a.className());
            b.add(p + "origin", a.origin());
            b.add(p + "activity", a.activity());
            b.add(p + "stuck_ms", a.stuckForMs());
        }
        return b;
    }

    /** Reads the abandoned modules of a list reply (none from a server that does not report them). */
    public static List<AbandonedModule> readAbandoned(Header h) throws ProtocolException {
        if (h.first("abandoned").isEmpty()) {
            return List.of();
        }
        int n = (int) number(h, "abandoned");
        List<AbandonedModule> out = new ArrayList<>(n);
        for (int i = 1; i <= n; i++) {
            String p = "abandoned." + i + ".";
            out.add(new AbandonedModule(text(h, p + "name"), text(h, p + "class"), text(h, p + "origin"),
                    text(h, p + "activity"), number(h, p + "stuck_ms")));
        }
        return out;
    }

    private static String abbreviate(String s) {
        return s.length() <= MAX_ERROR_CHARS ? s : s.substring(0, MAX_ERROR_CHARS) + "...";
    }

    /** Reads the modules of a reply. */
    public static List<ModuleView> read(Header h) throws ProtocolException {
        int n = (int) number(h, "modules");
        List<ModuleView> out = new ArrayList<>(n);
        for (int i = 1; i <= n; i++) {
            String p = "module." + i + ".";
            String typeName = text(h, p + "type");
            ModuleType type = ModuleType.byConfigName(typeName).orElseThrow(() ->
                    new ProtocolException(ErrorCode.BAD_HEADER, "unknown module type " + typeName + " in the reply"));
            ModuleState state;
            try {
                state = ModuleState.valueOf(text(h, p + "state"));
            } catch (IllegalArgumentException e) {
                throw new ProtocolException(ErrorCode.BAD_HEADER, "unknown module state in the reply: " + e.getMessage());
            }
            double rate;
            try {
                rate = Double.parseDouble(text(h, p + "rate_hz"));
            } catch (NumberFormatException e) {
                throw new ProtocolException(ErrorCode.BAD_HEADER, p + "rate_hz is not a number");
            }
            double cpu = Double.NaN;
            if (h.first(p + "cpu_percent").isPresent()) {
                try {
                    cpu = Double.parseDouble(h.first(p + "cpu_percent").get());
                } catch (NumberFormatException e) {
                    throw new ProtocolException(ErrorCode.BAD_HEADER, p + "cpu_percent is not a number");
                }
            }
            out.add(new ModuleView(text(h, p + "name"), type, text(h, p + "class"), state, rate,
                    number(h, p + "callbacks"), number(h, p + "failures"), number(h, p + "restarts"),
                    text(h, p + "last_error"), text(h, p + "origin"), cpu, h.all(p + "thread")));
        }
        return out;
    }

    private static String text(Header h, String key) throws ProtocolException {
        return h.first(key).orElseThrow(() -> new ProtocolException(ErrorCode.BAD_HEADER, "the reply lacks " + key));
    }

    private static long number(Header h, String key) throws ProtocolException {
        String t = text(h, key);
        try {
            long v = Long.parseLong(t);
            if (v < 0) {
                throw new NumberFormatException();
            }
            return v;
        } catch (NumberFormatException e) {
            throw new ProtocolException(ErrorCode.BAD_HEADER, key + "=" + t + " is not a count");
        }
    }
}
