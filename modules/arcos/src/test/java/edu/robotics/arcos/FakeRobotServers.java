package edu.robotics.arcos;

import edu.robotics.framework.DeviceContext;
import java.io.IOException;

/** Public access to a fake robot on a loopback port plus a device context aimed at it, for tests outside this package. */
public final class FakeRobotServers {
    private FakeRobotServers() {
    }

    /** Starts a fake P3AT (subclass {@code p3at}) on a free loopback port. */
    public static Handle start() {
        try {
            return new Handle(new FakeRobotServer(new FakeP3at()));
        } catch (IOException e) {
            throw new IllegalStateException("cannot start the fake robot: " + e.getMessage(), e);
        }
    }

    /** A running fake robot. */
    public static final class Handle implements AutoCloseable {
        private final FakeRobotServer server;
        private final TestDeviceContext context = new TestDeviceContext();

        private Handle(FakeRobotServer server) {
            this.server = server;
            context.parameters.set("p3at.port", server.endpoint());
        }

        /** One device context (real threads, system clock) whose {@code p3at.port} points at the robot. */
        public DeviceContext deviceContext() {
            return context;
        }

        /** TCP connections the robot accepted so far. */
        public int connections() {
            return server.connections.get();
        }

        /** Sets the STALL/BUMPERS word the robot reports. */
        public void setBumpers(int stallAndBumpersWord) {
            synchronized (server.robot) {
                server.robot.stallAndBumpers = stallAndBumpersWord;
            }
        }

        /** The robot's commanded translational velocity, mm/s. */
        public double velocityMmS() {
            synchronized (server.robot) {
                return server.robot.velMmS;
            }
        }

        /** Whether the robot moves now (a translational or rotational velocity is commanded). */
        public boolean moving() {
            synchronized (server.robot) {
                return server.robot.velMmS != 0 || server.robot.rotDegS != 0;
            }
        }

        /** A command as the robot received it: {@link System#nanoTime()} when it was read, and its text. */
        public record TimedCommand(long nanos, String command) {
        }

        /** Every command the robot received so far, with the time it was read off the socket, in order. */
        public java.util.List<TimedCommand> receivedWithTimes() {
            synchronized (server.robot) {
                return server.robot.received.stream().map(r -> new TimedCommand(r.nanos(), r.command().toString()))
                        .toList();
            }
        }

        /** Every command the robot received so far, as text ({@code "VEL 200"}), in order. */
        public java.util.List<String> received() {
            synchronized (server.robot) {
                return server.robot.received.stream().map(r -> r.command().toString()).toList();
            }
        }

        @Override
        public void close() throws Exception {
            server.close();
        }
    }
}
