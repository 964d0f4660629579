package edu.robotics.framework.task;

import java.time.Duration;
import java.util.ArrayList;
import java.util.List;

/** What an adviser emits in one control cycle: zero or more proposals. Immutable. */
public final class Plan {
    private static final Plan NONE = new Plan(List.of());

    private final List<Proposal> proposals;

    private Plan(List<Proposal> proposals) {
        this.proposals = List.copyOf(proposals);
    }

    /** Nothing to propose this cycle. */
    public static Plan none() {
        return NONE;
    }

    /** One task at a priority. */
    public static Plan of(int priority, Task task) {
        return new Plan(List.of(new Proposal(task, priority, null, null)));
    }

    /** One task at a priority, ended as timed out after {@code timeout}. */
    public static Plan of(int priority, Task task, Duration timeout) {
        return new Plan(List.of(new Proposal(task, priority, timeout, null)));
    }

    /** Several proposals. */
    public static Plan of(List<Proposal> proposals) {
        return new Plan(proposals);
    }

    /** This plan plus one more proposal. */
    public Plan and(int priority, Task task) {
        List<Proposal> all = new ArrayList<>(proposals);
        all.add(new Proposal(task, priority, null, null));
        return new Plan(all);
    }

    public List<Proposal> proposals() {
        return proposals;
    }

    public boolean isEmpty() {
        return proposals.isEmpty();
    }

    @Override
    public String toString() {
        return proposals.toString();
    }
}
