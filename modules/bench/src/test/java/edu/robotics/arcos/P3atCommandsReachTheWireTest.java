package edu.robotics.arcos;

import static org.assertj.core.api.Assertions.assertThat;
import static org.junit.jupiter.api.Assumptions.assumeTrue;

import edu.robotics.bench.devices.BenchP3at;
import edu.robotics.bench.devices.DeviceEnd;
import edu.robotics.bench.devices.PtyDeviceEnd;
import edu.robotics.bench.devices.TcpDeviceEnd;
import edu.robotics.framework.ManualClock;
import org.junit.jupiter.api.Test;

/**
 * The P3AT driver writes a drive command as soon as it is given, on a real TCP link and on a real
 * serial device (a pseudo-terminal through jSerialComm), with nothing else to prompt it: the device
 * clock is a manual clock that never moves (so no tick of the driver comes due) and the fake robot
 * sends nothing once the session is open (no SIP to read). No timing is asserted: the commands must
 * simply arrive (within a generous limit that only bounds a failing run).
 */
class P3atCommandsReachTheWireTest {
    private static final long LIMIT_MS = 10_000;

    @Test
    void aCommandReachesTheRobotOnTcpWithoutATickOrASip() throws Exception {
        commandsReachTheRobot(new TcpDeviceEnd());
    }

    @Test
    void aCommandReachesTheRobotOnASerialLinkWithoutATickOrASip() throws Exception {
        String why = PtyDeviceEnd.unavailableReason();
        assumeTrue(why == null, () -> "no pseudo-terminal: " + why);
        commandsReachTheRobot(new PtyDeviceEnd());
    }

    private static void commandsReachTheRobot(DeviceEnd end) throws Exception {
        TestDeviceContext context = new TestDeviceContext();
        context.clock = new ManualClock();
        try (BenchP3at robot = new BenchP3at(end, false)) {
            context.parameters.set("p3at.port", robot.endpoint());
            P3atBase base = P3atBase.open(context);
            try {
                robot.clearCommands();
                base.systemActive();
                assertThat(next(robot, Command.ENABLE).value()).as("ENABLE 1 once the system is active").isEqualTo(1);
                base.drive().setVelocity(300, 0);
                assertThat(next(robot, Command.VEL).value()).as("the task's VEL").isEqualTo(300);
                base.drive().stop();
                assertThat(next(robot, Command.VEL).value()).as("the task's stop").isZero();
            } finally {
                base.close();
            }
            // the stop sequence on close, in order (the fake may read it after close() returned)
            next(robot, Command.STOP);
            assertThat(next(robot, Command.ENABLE).value()).as("ENABLE 0 after STOP").isZero();
            next(robot, Command.CLOSE);
        }
    }

    /** The next {@code command} the robot reads, skipping others; fails after the limit. */
    private static CommandPacket next(BenchP3at robot, Command command) throws InterruptedException {
        long end = System.nanoTime() + LIMIT_MS * 1_000_000L;
        while (System.nanoTime() < end) {
            BenchP3at.Received r = robot.nextCommand(Math.max(1, (end - System.nanoTime()) / 1_000_000L));
            if (r != null && r.command().is(command)) {
                return r.command();
            }
        }
        throw new AssertionError("no " + command + " reached the robot within " + LIMIT_MS + " ms");
    }
}
