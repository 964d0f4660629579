package edu.robotics.live;

import edu.robotics.framework.Resource;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.runtime.RobotSystem;
import edu.robotics.framework.runtime.SystemAssembler;
import edu.robotics.framework.runtime.config.ConfigFile;
import edu.robotics.framework.runtime.fixtures.FakeDrive;
import edu.robotics.framework.runtime.schedule.ThreadScheduler;
import edu.robotics.recording.FlightRecorder;
import java.nio.file.Path;

/**
 * A real system on real threads (the live server needs them) with the synthetic laser and the busy
 * adviser, and a live server on an ephemeral loopback port.
 */
final class LiveTestSystem implements AutoCloseable {
    static final String CONFIG = """
            ICollaborationSpace=edu.robotics.DCS
            ITaskExecutor=edu.robotics.DfltExecutor
            IArbiter=edu.robotics.DfltArbiter
            ISensor=edu.robotics.live.fixtures.SyntheticLaser
            IAdviser=edu.robotics.live.fixtures.BusyAdviser
            status.period_s=0
            """;

    final RobotSystem system;
    final LiveServer server;
    /** The flight recorder running beside the server, or null. */
    FlightRecorder recorder;

    private LiveTestSystem(RobotSystem system, LiveServer server) {
        this.system = system;
        this.server = server;
    }

    static LiveTestSystem start(String extraConfig, LiveServer.Options options) throws Exception {
        return start(extraConfig, options, null);
    }

    /** With a flight recorder writing {@code recording} (the server's channel settings) from before start-up. */
    static LiveTestSystem start(String extraConfig, LiveServer.Options options, Path recording) throws Exception {
        RobotSystem system = new RobotSystem(new SystemAssembler().assemble(
                ConfigFile.parse("live.conf", null, CONFIG + extraConfig)), new ThreadScheduler());
        system.provideActuator(Resource.DRIVE, DriveActuator.class, new FakeDrive());
        LiveServer server;
        try {
            server = LiveServer.start(options, system.space(), system.scheduler().clock(), system.live());
        } catch (Exception e) {
            system.stop();
            throw e;
        }
        LiveTestSystem t = new LiveTestSystem(system, server);
        try {
            if (recording != null) {
                t.recorder = FlightRecorder.start(system.space(), system.scheduler().clock(), recording,
                        FlightRecorder.Options.DEFAULT.withChannels(options.channels()));
            }
            system.start();
        } catch (Exception e) {
            t.close();
            throw e;
        }
        return t;
    }

    String url() {
        return server.url();
    }

    /** Stops the system, then finishes the recording (if any). */
    void finishRecording() throws java.io.IOException {
        system.stop();
        if (recorder != null) {
            recorder.close();
        }
    }

    @Override
    public void close() {
        server.close();
        system.stop();
        if (recorder != null) {
            recorder.closeUnchecked();
        }
    }
}
