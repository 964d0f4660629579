package edu.robotics.bench.devices;

import edu.robotics.arcos.Command;
import edu.robotics.arcos.CommandPacket;
import edu.robotics.arcos.Commands;
import edu.robotics.arcos.ConfigPac;
import edu.robotics.arcos.PacketReader;
import edu.robotics.arcos.RobotIdentity;
import edu.robotics.arcos.Sip;
import java.io.IOException;
import java.util.Map;
import java.util.concurrent.BlockingQueue;
import java.util.concurrent.LinkedBlockingQueue;
import java.util.concurrent.TimeUnit;

/**
 * A Pioneer P3AT for the latency benchmarks, in real time on a {@link DeviceEnd}: it answers the
 * SYNC0-SYNC2 handshake, OPEN and CONFIG, sends a SIP every 100 ms once open (as the robot does),
 * and an extra one whenever the benchmark asks ({@link #sendSip}, with bumper bits), and hands every
 * command the driver sends to the benchmark with the time its last byte was read. It does not move:
 * the benchmarks look at the commands, not at odometry. The protocol's corner cases are the
 * driver tests' {@code FakeP3at}.
 */
public final class BenchP3at extends DeviceThread {
    /** A command as it arrived: {@code System.nanoTime()} when the read that completed it returned. */
    public record Received(long nanos, CommandPacket command) {
        /** Whether this is a motion command the benchmarks look at (VEL, RVEL, STOP, ESTOP). */
        public boolean isMotion() {
            return command.is(Command.VEL) || command.is(Command.RVEL) || command.is(Command.STOP)
                    || command.is(Command.ESTOP);
        }
    }

    private static final long SIP_PERIOD_NANOS = 100_000_000L;

    private final Thread sipTimer;
    private final PacketReader packets;
    private final BlockingQueue<Received> received = new LinkedBlockingQueue<>();
    private volatile boolean open;
    private int syncStep;
    private long readNanos;

    public BenchP3at(DeviceEnd end) {
        super(end, "bench-p3at");
        this.packets = new PacketReader((b, o, l) -> handle(CommandPacket.decode(b, o, l)));
        sipTimer = new Thread(this::sips, "bench-p3at-sip");
        sipTimer.setDaemon(true);
        startReading();
        sipTimer.start();
    }

    /** Whether a session is open (OPEN received). */
    public boolean open() {
        return open;
    }

    /** The next command received, waiting at most {@code timeoutMs}; null on timeout. */
    public Received nextCommand(long timeoutMs) throws InterruptedException {
        return received.poll(timeoutMs, TimeUnit.MILLISECONDS);
    }

    /** Drops the commands received so far. */
    public void clearCommands() {
        received.clear();
    }

    /**
     * Sends one SIP now with these stall-and-bumper bits (front bumpers are bits 9-15).
     *
     * @return {@code System.nanoTime()} right after the operating system took its last byte
     */
    public long sendSip(int stallAndBumpers) throws IOException {
        return writeTimed(sip(stallAndBumpers));
    }

    private static byte[] sip(int stallAndBumpers) {
        return Sip.builder().type(Sip.TYPE_MOVING).position(0, 0, 0).wheels(0, 0).battery(131)
                .stallAndBumpers(stallAndBumpers).flags(1).sonar(new int[0], new int[0]).optionalFields(4)
                .rotVel(0).build().encode();
    }

    @Override
    public void close() {
        shutdown(sipTimer);
    }

    @Override
    void disconnected() {
        open = false;
        syncStep = 0;
        packets.reset();
    }

    @Override
    void received(byte[] buf, int n, long nanos) {
        readNanos = nanos;
        packets.feed(buf, 0, n, nanos);
    }

    private void sips() {
        long next = System.nanoTime() + SIP_PERIOD_NANOS;
        while (!closed()) {
            long wait = next - System.nanoTime();
            if (wait > 0) {
                java.util.concurrent.locks.LockSupport.parkNanos(wait);
                continue;
            }
            next += SIP_PERIOD_NANOS;
            if (open) {
                write(sip(0));
            }
        }
    }

    private void handle(CommandPacket c) {
        if (!open) {
            int id = c.number();
            if (id == 0 || id == 1 || id == 2) {
                if (id == syncStep && id < 2) {
                    write(Commands.sync(id));
                    syncStep++;
                } else if (id == 2 && syncStep == 2) {
                    write(new RobotIdentity("P3AT", "Pioneer", "p3at").encode());
                    syncStep = 3;
                } else if (id == 1 && syncStep == 3) {
                    open = true;
                } else if (id == 0) {
                    write(Commands.sync(0));
                    syncStep = 1;
                }
            }
            return;
        }
        if (c.is(Command.CONFIG)) {
            write(config().encode());
        } else if (c.is(Command.CLOSE)) {
            open = false;
            syncStep = 0;
        }
        received.add(new Received(readNanos, c));
    }

    private static ConfigPac config() {
        return ConfigPac.of(Map.ofEntries(
                Map.entry("robot_type", "Pioneer"), Map.entry("subtype", "p3at"),
                Map.entry("serial_number", "BENCH"), Map.entry("four_mots", 1L),
                Map.entry("rot_vel_top", 300L), Map.entry("trans_vel_top", 1200L),
                Map.entry("name", "P3AT"), Map.entry("sip_cycle", 100L),
                Map.entry("watchdog", 2000L), Map.entry("rot_vel_max", 100L),
                Map.entry("trans_vel_max", 400L), Map.entry("kinematics_delay", 0L)));
    }
}
