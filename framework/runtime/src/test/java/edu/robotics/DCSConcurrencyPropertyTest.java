package edu.robotics;

import static org.assertj.core.api.Assertions.assertThat;

import edu.robotics.framework.Clock;
import edu.robotics.framework.Key;
import edu.robotics.framework.Post;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.CopyOnWriteArrayList;
import java.util.concurrent.CountDownLatch;
import java.util.concurrent.atomic.AtomicBoolean;
import java.util.concurrent.atomic.AtomicReference;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.constraints.IntRange;

/**
 * Concurrent posters and readers on one space: nothing lost, nothing reordered per key, sequence
 * numbers strictly increasing, readers never see a torn history.
 */
class DCSConcurrencyPropertyTest {

    /** A value that says who posted it and its per-poster order. */
    record Tagged(int poster, int n) {
    }

    @Property(tries = 25)
    void concurrentPostersLoseAndReorderNothing(@ForAll @IntRange(min = 2, max = 6) int posters,
                                                @ForAll @IntRange(min = 50, max = 600) int postsEach,
                                                @ForAll @IntRange(min = 1, max = 3) int keys) throws Exception {
        DCS dcs = new DCS(Clock.system(), posters * postsEach + 1);
        List<Key<Tagged>> keyList = new ArrayList<>();
        for (int k = 0; k < keys; k++) {
            keyList.add(Key.of("k/" + k, Tagged.class));
        }
        ConcurrentHashMap<String, List<Post<?>>> delivered = new ConcurrentHashMap<>();
        dcs.subscribe("k/", p -> delivered.computeIfAbsent(p.key().name(), n -> new CopyOnWriteArrayList<>()).add(p));

        AtomicReference<String> readerProblem = new AtomicReference<>();
        AtomicBoolean done = new AtomicBoolean();
        Thread reader = new Thread(() -> {
            while (!done.get()) {
                for (Key<Tagged> k : keyList) {
                    List<Post<Tagged>> h = dcs.history(k);
                    for (int i = 1; i < h.size(); i++) {
                        if (h.get(i).keyIndex() != h.get(i - 1).keyIndex() + 1
                                || h.get(i).sequence() <= h.get(i - 1).sequence()) {
                            readerProblem.compareAndSet(null, "torn history read on " + k);
                        }
                    }
                }
            }
        });
        reader.start();

        CountDownLatch go = new CountDownLatch(1);
        List<Thread> threads = new ArrayList<>();
        for (int t = 0; t < posters; t++) {
            int poster = t;
            Thread th = new Thread(() -> {
                try {
                    go.await();
                } catch (InterruptedException e) {
                    return;
                }
                for (int n = 0; n < postsEach; n++) {
                    dcs.post("p" + poster, keyList.get((poster + n) % keyList.size()), new Tagged(poster, n));
                }
            });
            threads.add(th);
            th.start();
        }
        go.countDown();
        for (Thread th : threads) {
            th.join();
        }
        done.set(true);
        reader.join();

        assertThat(readerProblem.get()).isNull();
        int total = 0;
        for (Key<Tagged> k : keyList) {
            List<Post<Tagged>> h = dcs.history(k);
            total += h.size();
            // per key: indices gapless, sequences strictly increasing, each poster's values in its order
            int[] lastN = new int[posters];
            java.util.Arrays.fill(lastN, -1);
            for (int i = 0; i < h.size(); i++) {
                Post<Tagged> p = h.get(i);
                assertThat(p.keyIndex()).isEqualTo(i);
                if (i > 0) {
                    assertThat(p.sequence()).isGreaterThan(h.get(i - 1).sequence());
                }
                assertThat(p.value().n()).isGreaterThan(lastN[p.value().poster()]);
                lastN[p.value().poster()] = p.value().n();
            }
            // listeners saw exactly the history, in the same order
            List<Post<?>> seen = delivered.getOrDefault(k.name(), List.of());
            assertThat(seen).hasSize(h.size());
            for (int i = 0; i < seen.size(); i++) {
                assertThat(seen.get(i).sequence()).isEqualTo(h.get(i).sequence());
            }
        }
        assertThat(total).isEqualTo(posters * postsEach);
        assertThat(dcs.postCount()).isEqualTo(posters * postsEach);
    }
}
