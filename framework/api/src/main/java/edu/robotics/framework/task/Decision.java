package edu.robotics.framework.task;

import java.util.ArrayList;
import java.util.List;

/**
 * The arbiter's verdict on one cycle: proposals to commit (in order), proposals rejected, and
 * running tasks to interrupt to make room. Immutable; build with {@link #builder()}.
 */
public final class Decision {

    /** A rejected proposal with the reason, for logs and the adviser. */
    public record Rejection(Proposal proposal, String reason) {
    }

    /** A running task to interrupt, with the reason. */
    public record Interruption(ActiveTask task, String reason) {
    }

    private final List<Proposal> committed;
    private final List<Rejection> rejected;
    private final List<Interruption> interrupted;

    private Decision(List<Proposal> committed, List<Rejection> rejected, List<Interruption> interrupted) {
        this.committed = List.copyOf(committed);
        this.rejected = List.copyOf(rejected);
        this.interrupted = List.copyOf(interrupted);
    }

    public static Builder builder() {
        return new Builder();
    }

    public List<Proposal> committed() {
        return committed;
    }

    public List<Rejection> rejected() {
        return rejected;
    }

    public List<Interruption> interrupted() {
        return interrupted;
    }

    /** Accumulates a decision. */
    public static final class Builder {
        private final List<Proposal> committed = new ArrayList<>();
        private final List<Rejection> rejected = new ArrayList<>();
        private final List<Interruption> interrupted = new ArrayList<>();

        public Builder commit(Proposal p) {
            committed.add(p);
            return this;
        }

        public Builder reject(Proposal p, String reason) {
            rejected.add(new Rejection(p, reason));
            return this;
        }

        public Builder interrupt(ActiveTask t, String reason) {
            interrupted.add(new Interruption(t, reason));
            return this;
        }

        public Decision build() {
            return new Decision(committed, rejected, interrupted);
        }
    }
}
