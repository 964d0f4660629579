package edu.robotics;

import edu.robotics.framework.Parameters;
import edu.robotics.framework.data.Pose2D;
import org.slf4j.Logger;

/**
 * The laser mounting keys a module had before the mount became a device parameter
 * ({@code ObjectSensor.laser_x_mm}, {@code laser_y_mm}, {@code laser_heading_deg}; ObjectAdvisor's
 * {@code laser_x_mm}): still honoured, as deprecated aliases. When a configuration sets any of them, the
 * module warns once, naming the file and line and the parameter to use instead, and uses them instead
 * of the mount the scans carry, so an old configuration keeps behaving as it did.
 */
final class LaserMountAlias {
    static final String X = "laser_x_mm";
    static final String Y = "laser_y_mm";
    static final String HEADING = "laser_heading_deg";

    private LaserMountAlias() {
    }

    /**
     * The mount the deprecated keys give, or null when the configuration sets none of them. The keys a
     * module does not declare count as 0.
     *
     * @param module the module's parameter namespace, for the warning
     */
    static Pose2D read(Parameters p, String module, Logger log, String... declared) {
        String[] keys = declared.length == 0 ? new String[] {X, Y, HEADING} : declared;
        StringBuilder set = new StringBuilder();
        for (String k : keys) {
            if (p.isSet(k)) {
                set.append(set.length() == 0 ? "" : ", ").append(module).append('.').append(k).append(" (")
                        .append(p.origin(k)).append(')');
            }
        }
        if (set.length() == 0) {
            return null;
        }
        double x = has(keys, X) ? p.real(X) : 0;
        double y = has(keys, Y) ? p.real(Y) : 0;
        double h = has(keys, HEADING) ? p.real(HEADING) : 0;
        Pose2D mount = new Pose2D(x, y, Math.toRadians(h));
        log.warn("{} is deprecated: the laser mount is the device parameter lms200.mount or hokuyo.mount"
                + " (X_MM,Y_MM,HEADING_DEG), which every scan carries; {} uses {},{},{} instead of the scans' mount",
                set, module, fmt(x), fmt(y), fmt(h));
        return mount;
    }

    private static boolean has(String[] keys, String k) {
        for (String s : keys) {
            if (s.equals(k)) {
                return true;
            }
        }
        return false;
    }

    private static String fmt(double v) {
        return v == Math.rint(v) ? Long.toString((long) v) : Double.toString(v);
    }
}
