package edu.robotics.app.space;

import edu.robotics.space.mqtt.BrokerAddress;
import edu.robotics.space.mqtt.EmbeddedBroker;
import java.io.IOException;
import java.io.PrintWriter;
import java.util.concurrent.Callable;
import java.util.concurrent.CountDownLatch;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;

/**
 * {@code robot.jar broker [--listen HOST:PORT]}: the embedded MQTT broker (Moquette, MQTT 3.1.1) in a
 * process of its own, for machines without Mosquitto (./run-demo uses it so, with ROBOTS=2). Prints
 * {@code LISTENING HOST:PORT} when it accepts connections; runs until SIGINT/SIGTERM.
 */
@Command(name = "broker", mixinStandardHelpOptions = true,
        description = "Runs the embedded MQTT broker (Moquette, MQTT 3.1.1) until stopped; robots connect with"
                + " space.broker=mqtt://HOST:PORT and space.protocol=3.1.1.")
public final class BrokerCommand implements Callable<Integer> {
    @Spec
    private CommandSpec spec;

    @Option(names = "--listen", paramLabel = "HOST:PORT", defaultValue = "127.0.0.1:1883",
            description = "where to listen (default: ${DEFAULT-VALUE}; port 0: any free one)")
    private String listen;

    @Override
    public Integer call() throws Exception {
        PrintWriter out = spec.commandLine().getOut();
        PrintWriter err = spec.commandLine().getErr();
        BrokerAddress at;
        try {
            at = BrokerAddress.embeddedListener(listen);
        } catch (IllegalArgumentException e) {
            err.println("broker: --listen: " + e.getMessage());
            err.flush();
            return 2;
        }
        EmbeddedBroker broker;
        try {
            broker = EmbeddedBroker.start(at.host(), at.port());
        } catch (IOException e) {
            err.println("broker: " + e.getMessage());
            err.flush();
            return 1;
        }
        CountDownLatch stopped = new CountDownLatch(1);
        Runtime.getRuntime().addShutdownHook(new Thread(() -> {
            broker.close();
            stopped.countDown();
        }, "broker shutdown"));
        out.println("LISTENING " + broker.host() + ":" + broker.port());
        out.flush();
        stopped.await();
        return 0;
    }
}
