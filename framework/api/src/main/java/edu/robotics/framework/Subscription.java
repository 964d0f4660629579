package edu.robotics.framework;

/** A registered listener; closing it stops further deliveries. Closing twice is harmless. */
public interface Subscription extends AutoCloseable {
    @Override
    void close();
}
