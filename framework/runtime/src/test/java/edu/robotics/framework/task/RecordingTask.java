package edu.robotics.framework.task;

import edu.robotics.framework.Resource;
import java.util.ArrayList;
import java.util.List;
import java.util.Set;

/** A test task that finishes after a number of steps and records every call it gets. */
final class RecordingTask implements Task {
    final String label;
    final int stepsToFinish;
    final Set<Resource> requirements;
    final List<String> log;
    int starts;
    int steps;
    int ends;
    Boolean endedInterrupted;
    RuntimeException throwOnStep;

    RecordingTask(String label, int stepsToFinish, List<String> log, Resource... requirements) {
        this.label = label;
        this.stepsToFinish = stepsToFinish;
        this.log = log;
        this.requirements = Set.of(requirements);
    }

    @Override
    public Set<Resource> requirements() {
        return requirements;
    }

    @Override
    public void start(TaskContext context) {
        starts++;
        steps = 0;
        log.add(label + ".start");
    }

    @Override
    public void step(TaskContext context) {
        if (throwOnStep != null) {
            throw throwOnStep;
        }
        steps++;
        log.add(label + ".step");
    }

    @Override
    public boolean finished(TaskContext context) {
        return steps >= stepsToFinish;
    }

    @Override
    public void end(TaskContext context, boolean interrupted) {
        ends++;
        endedInterrupted = interrupted;
        log.add(label + ".end" + (interrupted ? "(interrupted)" : ""));
    }

    @Override
    public String name() {
        return label;
    }

    static List<String> newLog() {
        return new ArrayList<>();
    }
}
