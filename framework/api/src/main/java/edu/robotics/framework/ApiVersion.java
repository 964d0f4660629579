package edu.robotics.framework;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;
import java.util.Properties;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

/**
 * A version of the framework API, {@code MAJOR.MINOR}. A plugin jar declares the version it was
 * built against in its manifest ({@value #MANIFEST_ATTRIBUTE}{@code : 1.0}); the runtime loads it
 * when {@link #supports} says so: the same major version, and a minor no newer than the runtime's.
 * A new minor only adds to the API, so a plugin built against 1.0 runs on 1.3; a plugin built
 * against 1.3 may use what 1.0 lacks, and a new major may break compiled plugins.
 *
 * <p>History: 1.0 the first declared API; 1.1 adds live parameters ({@link ParameterDeclarations#live()},
 * {@link IModule#parametersChanged}, {@link ParameterSpec#live()}).
 *
 * @param major incremented for a change that breaks compiled plugins
 * @param minor incremented for an addition
 */
public record ApiVersion(int major, int minor) implements Comparable<ApiVersion> {
    // before CURRENT: static fields initialise in order, and reading CURRENT parses
    private static final Pattern FORM = Pattern.compile("(\\d{1,4})\\.(\\d{1,4})");

    /** The manifest attribute a plugin jar declares its API version in. */
    public static final String MANIFEST_ATTRIBUTE = "Robot-Api-Version";

    /** The version a plugin without a declaration is taken to be built against: the API before declarations. */
    public static final ApiVersion UNDECLARED = new ApiVersion(1, 0);

    /** The version of this API (from the build: property {@code robot.api.version} of framework/api). */
    public static final ApiVersion CURRENT = readCurrent();

    public ApiVersion {
        if (major < 0 || minor < 0) {
            throw new IllegalArgumentException("an API version has no negative parts: " + major + "." + minor);
        }
    }

    /**
     * Parses {@code MAJOR.MINOR} (blanks around it are ignored).
     *
     * @throws IllegalArgumentException naming the text when it is not of that form
     */
    public static ApiVersion parse(String text) {
        Matcher m = FORM.matcher(text.strip());
        if (!m.matches()) {
            throw new IllegalArgumentException("'" + text + "' is not an API version: expected MAJOR.MINOR, e.g. "
                    + CURRENT);
        }
        return new ApiVersion(Integer.parseInt(m.group(1)), Integer.parseInt(m.group(2)));
    }

    /** Whether a plugin built against {@code builtAgainst} runs on this version: same major, minor not newer. */
    public boolean supports(ApiVersion builtAgainst) {
        return builtAgainst.major == major && builtAgainst.minor <= minor;
    }

    @Override
    public int compareTo(ApiVersion o) {
        return major != o.major ? Integer.compare(major, o.major) : Integer.compare(minor, o.minor);
    }

    @Override
    public String toString() {
        return major + "." + minor;
    }

    private static ApiVersion readCurrent() {
        Properties p = new Properties();
        try (InputStream in = ApiVersion.class.getResourceAsStream("api-version.properties")) {
            if (in == null) {
                throw new IllegalStateException("edu/robotics/framework/api-version.properties is missing from the"
                        + " framework API's class path: build framework/api with Maven");
            }
            p.load(in);
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read the framework API version", e);
        }
        String v = p.getProperty("api.version", "");
        try {
            return parse(v);
        } catch (IllegalArgumentException e) {
            throw new IllegalStateException("api-version.properties holds '" + v + "', not a filtered MAJOR.MINOR:"
                    + " build framework/api with Maven (resource filtering)", e);
        }
    }
}
