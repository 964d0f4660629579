package edu.robotics.framework.runtime.injection;

import static edu.robotics.framework.runtime.injection.LiveSystem.eventually;
import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.ModuleState;
import edu.robotics.framework.runtime.AbandonedModule;
import edu.robotics.framework.runtime.ModuleView;
import java.nio.file.Path;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * Modules that never return from their constructor or configure(), or that run out of memory while
 * being made, injected over a real socket (runtime.configure_bound_ms=500): each change is refused
 * at the bound, the module is abandoned and listed as such, and the server keeps serving every
 * connection slot; the next, well-behaved change goes through.
 */
class HostileModuleInjectionTest {
    @TempDir
    Path dir;

    private static void assertRefused(ThrowingCall call, String... message) {
        var refusal = assertThatThrownBy(call::run).isInstanceOf(ProtocolException.class);
        for (String m : message) {
            refusal.hasMessageContaining(m);
        }
        refusal.extracting(e -> ((ProtocolException) e).code()).isEqualTo(ErrorCode.REFUSED);
    }

    @FunctionalInterface
    private interface ThrowingCall {
        void run() throws Exception;
    }

    /** More connections one after the other than the server has slots: a lost slot would answer busy. */
    private static void assertEverySlotServes(LiveSystem live) throws Exception {
        for (int i = 0; i < InjectionServer.MAX_CONNECTIONS + 2; i++) {
            try (InjectionClient c = live.client()) {
                assertThat(c.list()).isNotEmpty();
            }
        }
    }

    private static void assertANormalInjectionSucceeds(InjectionClient client, LiveSystem live) throws Exception {
        ModuleView v = client.inject("ISensor", "injected.TickSensor", null, Map.of("rate_hz", "100"),
                ModuleJars.tickSensor("v1"));
        assertThat(v.state()).isEqualTo(ModuleState.ACTIVE);
        live.awaitCounterAdvances(10);
        live.assertCounterGaplessAndNeverRestarted();
    }

    @Test
    void aConstructorThatNeverReturnsIsRefusedAtTheBoundAndTheServerStaysUsable() throws Exception {
        try (LiveSystem live = LiveSystem.start(dir, "runtime.configure_bound_ms=500");
             InjectionClient client = live.client()) {
            assertRefused(() -> client.inject("ISensor", "injected.ConstructorHangs", null, Map.of(),
                    ModuleJars.constructorNeverReturns()), "constructor", "did not return within 500 ms");
            List<AbandonedModule> abandoned = client.abandoned();
            assertThat(abandoned).singleElement().satisfies(a -> {
                assertThat(a.name()).isEqualTo("ConstructorHangs");
                assertThat(a.className()).isEqualTo("injected.ConstructorHangs");
                assertThat(a.activity()).isEqualTo("constructor");
                assertThat(a.origin()).startsWith("injected from 127.0.0.1:");
            });
            assertThat(live.moduleNames()).doesNotContain("ConstructorHangs");
            assertEverySlotServes(live);
            assertANormalInjectionSucceeds(client, live);
        }
    }

    @Test
    void aConfigureThatNeverReturnsIsRefusedAtTheBoundAndTheModuleIsAbandoned() throws Exception {
        try (LiveSystem live = LiveSystem.start(dir, "runtime.configure_bound_ms=500");
             InjectionClient client = live.client()) {
            assertRefused(() -> client.inject("ISensor", "injected.ConfigureHangs", null, Map.of(),
                    ModuleJars.configureNeverReturns()), "configure", "did not return within 500 ms");
            assertThat(client.abandoned()).singleElement().satisfies(a -> {
                assertThat(a.name()).isEqualTo("ConfigureHangs");
                assertThat(a.activity()).isEqualTo("configure");
            });
            assertThat(live.moduleNames()).doesNotContain("ConfigureHangs");
            assertEverySlotServes(live);
            assertANormalInjectionSucceeds(client, live);
            // the same name can be used again: the abandoned module does not hold it
            ModuleView again = client.inject("ISensor", "injected.TickSensor", "ConfigureHangs", Map.of(),
                    ModuleJars.tickSensor("v2"));
            assertThat(again.state()).isEqualTo(ModuleState.ACTIVE);
        }
    }

    @Test
    void aConstructorRunningOutOfMemoryIsRefusedEveryTimeAndTheServerKeepsAnswering() throws Exception {
        try (LiveSystem live = LiveSystem.start(dir)) {
            // more attempts than the server has connection threads: each one used to kill a thread
            for (int i = 0; i < InjectionServer.MAX_CONNECTIONS + 2; i++) {
                try (InjectionClient client = live.client()) {
                    assertRefused(() -> client.inject("ISensor", "injected.ConstructorOutOfMemory", null, Map.of(),
                            ModuleJars.constructorRunsOutOfMemory()), "OutOfMemoryError");
                }
            }
            assertEverySlotServes(live);
            assertThat(live.system.isRunning()).isTrue();
            live.awaitControlCycles(3);
            live.assertCounterGaplessAndNeverRestarted();
        }
    }

    @Test
    void threadsAModuleStartsItselfAreListedWithIt() throws Exception {
        try (LiveSystem live = LiveSystem.start(dir); InjectionClient client = live.client()) {
            client.inject("ISensor", "injected.OwnThread", null, Map.of(), ModuleJars.startsItsOwnThread());
            assertThat(eventually(() -> live.system.module("OwnThread").orElseThrow().threads().contains("own-worker")))
                    .as("the module's own thread is seen").isTrue();
            ModuleView listed = client.list().stream().filter(m -> m.name().equals("OwnThread")).findFirst()
                    .orElseThrow();
            assertThat(listed.threads()).containsExactly("own-worker");
            // the framework's own threads (the module's strand, its workers) are not the module's
            ModuleView counting = client.list().stream().filter(m -> m.name().equals("CountingSensor")).findFirst()
                    .orElseThrow();
            assertThat(counting.threads()).isEmpty();
        }
    }
}
