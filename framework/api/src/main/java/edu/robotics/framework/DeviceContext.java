package edu.robotics.framework;

import org.slf4j.Logger;

/** What a {@link SharedDevice} sees of the framework: like a {@link ModuleContext}, plus actuator registration. */
public interface DeviceContext {

    /** The device name, used as the source of its posts ({@code "p3at"}). */
    String name();

    /** The space, posting as the device. Listeners run on the device's own framework thread. */
    Space space();

    Clock clock();

    /** All parameters of the system (a device reads its own, {@code p3at.*}). */
    Parameters parameters();

    Logger logger();

    /** Background threads owned by the device, stopped when it closes. */
    Workers workers();

    /** Runs an action on the device's own framework thread. */
    void execute(Runnable action);

    ControlLoopStatus controlLoop();

    /** Makes an actuator available to tasks that declare {@code resource} among their requirements. */
    <A> void provideActuator(Resource resource, Class<A> type, A actuator);
}
