package edu.robotics.app;

import edu.robotics.framework.ExitActions;
import edu.robotics.framework.runtime.LiveSettings;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemPlan;
import edu.robotics.framework.runtime.injection.InjectionConfig;
import edu.robotics.framework.runtime.injection.SharedSecret;
import edu.robotics.framework.runtime.params.ModuleParameters;
import edu.robotics.live.LiveServer;
import edu.robotics.recording.ChannelCatalogue;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Optional;

/**
 * {@code robot.jar}'s live server ({@code --live PORT} or {@code live.port=}, docs/live.md): its
 * settings from the configuration, the injection token changes need, starting it before the system
 * starts (a port in use stops the run before anything moved), and closing it at exit.
 */
final class LiveView implements AutoCloseable {
    private final LiveServer server;
    private final ExitActions.Registration exit;

    private LiveView(LiveServer server) {
        this.server = server;
        this.exit = ExitActions.register("close the live server", server::close);
    }

    /**
     * Starts the live server when the configuration or the command line asks for one.
     *
     * @param cliPort  {@code --live PORT}, or null
     * @param channels the recorder's channel format and encoding (live and recorded channels agree)
     * @throws IOException saying why it cannot run (token file unreadable, port in use)
     */
    static Optional<LiveView> open(SystemPlan plan, RobotSystem system, ChannelCatalogue.Settings channels,
                                   Integer cliPort, String configName) throws IOException {
        ModuleParameters p = new ModuleParameters(null, plan.parameters());
        LiveSettings s = LiveSettings.from(p);
        if (cliPort != null) {
            s = s.withPort(cliPort, "--live");
        }
        if (s.port().isEmpty()) {
            return Optional.empty();
        }
        Optional<Path> tokenFile = InjectionConfig.from(p).tokenFile();
        Optional<SharedSecret> token = Optional.empty();
        if (tokenFile.isPresent()) {
            try {
                token = Optional.of(SharedSecret.of(SharedSecret.readToken(tokenFile.get())));
            } catch (IOException e) {
                throw new IOException("injection.token_file=" + tokenFile.get() + ": " + e.getMessage(), e);
            }
        }
        LiveServer.Options o = LiveServer.Options.DEFAULT.withBind(s.bind()).withPort(s.port().getAsInt())
                .withMaxClients(s.maxClients()).withQueuePerTopic(s.queuePerTopic()).withChannels(channels)
                .withToken(token).withName("robot " + configName);
        return Optional.of(new LiveView(LiveServer.start(o, system.space(), system.scheduler().clock(),
                system.live())));
    }

    String url() {
        return server.url();
    }

    boolean acceptsChanges() {
        return server.acceptsChanges();
    }

    @Override
    public void close() {
        exit.close();
        server.close();
    }
}
