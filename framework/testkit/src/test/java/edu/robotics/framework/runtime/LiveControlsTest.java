package edu.robotics.framework.runtime;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import edu.robotics.framework.Post;
import edu.robotics.framework.Resource;
import edu.robotics.framework.data.TaskEvent;
import edu.robotics.framework.motion.DriveActuator;
import edu.robotics.framework.motion.DriveForTask;
import edu.robotics.framework.runtime.fixtures.FakeDrive;
import edu.robotics.framework.runtime.fixtures.ScriptedAdviser;
import edu.robotics.framework.runtime.fixtures.TunableSensor;
import edu.robotics.framework.task.Plan;
import edu.robotics.framework.testkit.TestSystem;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** Live controls on the manual clock: live parameters, adviser switches, the module listing. */
class LiveControlsTest {
    private static final Duration MS_100 = Duration.ofMillis(100);

    @Test
    void aLiveParameterSetWhileRunningIsSeenByItsModuleFromTheNextCallback() throws Exception {
        TunableSensor s = new TunableSensor();
        try (TestSystem sys = TestSystem.builder().sensor(s).build()) {
            sys.advance(MS_100);
            assertThat(sys.latest(TunableSensor.OUT)).contains(1.0);
            LiveControls.Parameter p = sys.system().live().setParameter("TunableSensor.gain", "3", "live from test");
            assertThat(p.value()).isEqualTo("3");
            assertThat(p.origin()).isEqualTo("live from test");
            assertThat(s.changes).containsExactly(Set.of("TunableSensor.gain"));
            sys.advance(MS_100);
            assertThat(sys.latest(TunableSensor.OUT)).contains(6.0); // 3 * the second count
        }
    }

    @Test
    void anInvalidValueIsRefusedWithTheReasonAndTheOldValueStays() throws Exception {
        TunableSensor s = new TunableSensor();
        try (TestSystem sys = TestSystem.builder().sensor(s).parameter("TunableSensor.gain", "2").build()) {
            LiveControls live = sys.system().live();
            assertThatThrownBy(() -> live.setParameter("TunableSensor.gain", "250", "test"))
                    .isInstanceOf(LiveControls.RefusedException.class)
                    .hasMessageContaining("TunableSensor.gain=250 is out of range").hasMessageContaining("[0, 100]");
            assertThatThrownBy(() -> live.setParameter("TunableSensor.gain", "fast", "test"))
                    .hasMessageContaining("is not a number");
            assertThat(live.parameter("TunableSensor.gain").orElseThrow().value()).isEqualTo("2");
            assertThat(s.changes).isEmpty();
            sys.advance(MS_100);
            assertThat(sys.latest(TunableSensor.OUT)).contains(2.0);
        }
    }

    @Test
    void aParameterItsModuleDoesNotDeclareLiveIsRefused() throws Exception {
        try (TestSystem sys = TestSystem.builder().sensor(new TunableSensor()).build()) {
            assertThatThrownBy(() -> sys.system().live().setParameter("TunableSensor.offset", "1", "test"))
                    .hasMessageContaining("read at configuration only");
            assertThatThrownBy(() -> sys.system().live().setParameter("control.rate_hz", "20", "test"))
                    .hasMessageContaining("read at configuration only");
            assertThatThrownBy(() -> sys.system().live().setParameter("TunableSensor.nope", "1", "test"))
                    .hasMessageContaining("unknown parameter TunableSensor.nope");
        }
    }

    @Test
    void everyDeclaredParameterIsListedWithItsValueOriginAndLiveness() throws Exception {
        try (TestSystem sys = TestSystem.builder().sensor(new TunableSensor()).parameter("TunableSensor.offset", "4")
                .build()) {
            List<LiveControls.Parameter> all = sys.system().live().parameters();
            LiveControls.Parameter gain = find(all, "TunableSensor.gain");
            LiveControls.Parameter offset = find(all, "TunableSensor.offset");
            LiveControls.Parameter rate = find(all, "control.rate_hz");
            assertThat(gain.spec().live()).isTrue();
            assertThat(gain.value()).isEqualTo("1.0");
            assertThat(gain.origin()).isEqualTo("default");
            assertThat(offset.spec().live()).isFalse();
            assertThat(offset.value()).isEqualTo("4");
            assertThat(rate.spec().live()).isFalse();
            assertThat(find(all, "live.bind").value()).isEqualTo("127.0.0.1");
        }
    }

    private static LiveControls.Parameter find(List<LiveControls.Parameter> all, String key) {
        return all.stream().filter(p -> p.key().equals(key)).findFirst().orElseThrow(() -> new AssertionError(key));
    }

    @Test
    void aDisabledAdviserIsNotAskedToAdviseAndItsRunningTaskIsInterrupted() throws Exception {
        ScriptedAdviser adviser = new ScriptedAdviser();
        DriveForTask drive = new DriveForTask(300, 0, Duration.ofSeconds(10));
        adviser.plans.add(Plan.of(5, drive));
        FakeDrive motors = new FakeDrive();
        try (TestSystem sys = TestSystem.builder().adviser(adviser)
                .actuator(Resource.DRIVE, DriveActuator.class, motors).build()) {
            sys.advance(MS_100);
            LiveControls live = sys.system().live();
            LiveControls.ModuleStatus listed = status(live, "ScriptedAdviser");
            assertThat(listed.enabled()).isTrue();
            assertThat(listed.tasks()).extracting(LiveControls.RunningTask::name).containsExactly(drive.name());

            List<LiveControls.RunningTask> interrupted = live.setAdviserEnabled("ScriptedAdviser", false);
            assertThat(interrupted).extracting(LiveControls.RunningTask::name).containsExactly(drive.name());
            int asked = adviser.adviseTimes.size();
            sys.advance(Duration.ofMillis(500));
            assertThat(adviser.adviseTimes).hasSize(asked);
            assertThat(motors.last()).isEqualTo("stop");
            List<String> states = new ArrayList<>();
            for (Post<TaskEvent> p : sys.space().history(TaskEvent.KEY)) {
                states.add(p.value().state() + " " + p.value().detail());
            }
            assertThat(states).contains("INTERRUPTED ScriptedAdviser was disabled");
            assertThat(status(live, "ScriptedAdviser").enabled()).isFalse();
            assertThat(status(live, "ScriptedAdviser").tasks()).isEmpty();

            assertThat(live.setAdviserEnabled("ScriptedAdviser", true)).isEmpty();
            sys.advance(MS_100);
            assertThat(adviser.adviseTimes).hasSize(asked + 1);
        }
    }

    @Test
    void onlyAnAdviserCanBeSwitchedOff() throws Exception {
        try (TestSystem sys = TestSystem.builder().sensor(new TunableSensor()).build()) {
            assertThatThrownBy(() -> sys.system().live().setAdviserEnabled("TunableSensor", false))
                    .hasMessageContaining("not an IAdviser");
            assertThatThrownBy(() -> sys.system().live().setAdviserEnabled("Nobody", false))
                    .hasMessageContaining("no module named Nobody");
        }
    }

    private static LiveControls.ModuleStatus status(LiveControls live, String name) {
        return live.modules().stream().filter(m -> m.module().name().equals(name)).findFirst().orElseThrow();
    }
}
