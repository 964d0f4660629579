package edu.robotics.space.mqtt;

import edu.robotics.framework.Post;
import edu.robotics.framework.data.MapLandmark;
import edu.robotics.framework.fleet.Fleet;
import java.io.BufferedReader;
import java.io.InputStreamReader;
import java.nio.charset.StandardCharsets;

/**
 * A second robot in a process of its own, for {@link TwoProcessesTest}: {@code SpacePeerMain BROKER ROBOT OTHER}
 * prints {@code READY} once connected, then obeys lines on standard input: {@code post ID X Y} posts a
 * landmark, {@code count} prints {@code COUNT N}, the number of OTHER's landmarks it holds.
 */
public final class SpacePeerMain {
    private SpacePeerMain() {
    }

    public static void main(String[] args) throws Exception {
        try (SpaceRobot r = SpaceRobot.start(args[1], args[0])) {
            r.awaitConnected();
            System.out.println("READY");
            System.out.flush();
            BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
            for (String line = in.readLine(); line != null; line = in.readLine()) {
                String[] w = line.strip().split(" ");
                if (w[0].equals("post")) {
                    r.post(MapLandmark.key(w[1]), new MapLandmark(w[1], Double.parseDouble(w[2]), Double.parseDouble(w[3]),
                            0.15, "cylinder", 0));
                    System.out.println("POSTED " + w[1]);
                } else if (w[0].equals("count")) {
                    r.sys.runUntilIdle();
                    long n = r.sys.space().latestWithPrefix(Fleet.PREFIX + args[2] + "/" + MapLandmark.PREFIX).stream()
                            .map(Post::value).filter(MapLandmark.class::isInstance).count();
                    System.out.println("COUNT " + n);
                }
                System.out.flush();
            }
        }
        System.exit(0);
    }
}
