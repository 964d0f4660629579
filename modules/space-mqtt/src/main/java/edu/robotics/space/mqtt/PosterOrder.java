package edu.robotics.space.mqtt;

import java.util.concurrent.ConcurrentHashMap;

/**
 * Keeps the order of each poster's values per key and makes redelivery harmless: a message is taken
 * only when its (epoch, seq) is greater than that of the last message taken for the same robot and
 * key. QoS 1 may deliver a message twice, a robot re-sends everything after a reconnect, and the
 * broker hands out retained values on every subscription: all of these arrive as duplicates or as
 * older values and are dropped. Epochs are compared only between messages of one robot (its own
 * restarts, on its own clock), never between robots; wall clocks never order anything.
 * Thread-safe.
 */
public final class PosterOrder {

    /** What to do with a message. */
    public enum Verdict {
        /** newer than anything taken for this robot and key: take it */
        NEW,
        /** the same (epoch, seq) as the last one taken: a redelivery */
        DUPLICATE,
        /** older than the last one taken: arrived out of order, the newer value stands */
        OLDER
    }

    private record Mark(long epoch, long seq) {
        int compare(long e, long s) {
            int c = Long.compare(e, epoch);
            return c != 0 ? c : Long.compare(s, seq);
        }
    }

    private final ConcurrentHashMap<String, Mark> marks = new ConcurrentHashMap<>();

    /** Judges a message and, when it is new, records it as the last one taken. */
    public Verdict offer(String robot, String key, long epoch, long seq) {
        Verdict[] out = new Verdict[1];
        marks.compute(robot + '\u0000' + key, (k, old) -> {
            if (old == null || old.compare(epoch, seq) > 0) {
                out[0] = Verdict.NEW;
                return new Mark(epoch, seq);
            }
            out[0] = old.compare(epoch, seq) == 0 ? Verdict.DUPLICATE : Verdict.OLDER;
            return old;
        });
        return out[0];
    }

    /** The highest sequence number taken from a robot in its latest epoch seen, 0 if none. */
    public long highestSeq(String robot) {
        long bestEpoch = Long.MIN_VALUE;
        long best = 0;
        String prefix = robot + '\u0000';
        for (var e : marks.entrySet()) {
            if (e.getKey().startsWith(prefix)) {
                Mark m = e.getValue();
                if (m.epoch > bestEpoch || m.epoch == bestEpoch && m.seq > best) {
                    bestEpoch = m.epoch;
                    best = m.seq;
                }
            }
        }
        return best;
    }
}
