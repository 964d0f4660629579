package edu.robotics.framework.runtime;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.Enumeration;
import java.util.List;

/**
 * The module classes shipped with the framework, listed by each artifact in
 * {@code META-INF/services/edu.robotics.framework.IModule} (merged by the shade plugin). Used for
 * suggestions in configuration errors and for {@code --list-modules}; nothing is instantiated here.
 */
public final class BuiltInModules {
    private static final String RESOURCE = "META-INF/services/edu.robotics.framework.IModule";

    private BuiltInModules() {
    }

    /** Fully qualified names of the built-in modules on a class loader. */
    public static List<String> classNames(ClassLoader loader) {
        List<String> out = new ArrayList<>();
        try {
            Enumeration<URL> urls = loader.getResources(RESOURCE);
            while (urls.hasMoreElements()) {
                try (BufferedReader r = new BufferedReader(new InputStreamReader(urls.nextElement().openStream(),
                        StandardCharsets.UTF_8))) {
                    String line;
                    while ((line = r.readLine()) != null) {
                        int hash = line.indexOf('#');
                        String name = (hash >= 0 ? line.substring(0, hash) : line).strip();
                        if (!name.isEmpty() && !out.contains(name)) {
                            out.add(name);
                        }
                    }
                }
            }
        } catch (IOException e) {
            // suggestions are a convenience; without the list, errors just lack a "did you mean"
        }
        return out;
    }
}
