package edu.robotics.framework;

/**
 * Devices shared by several modules: the P3AT base serves both {@code P3ATSonar} and
 * {@code P3ATBump} over one serial connection. The first {@link #acquire} opens the device with its
 * factory; later calls with the same name return the same instance; the device closes when the
 * last module that acquired it closes.
 */
public interface Devices {

    /**
     * Returns the device registered under {@code name}, opening it with {@code factory} if it is not
     * open yet. Fails if a device of that name exists with another type.
     */
    <D extends SharedDevice> D acquire(String name, Class<D> type, DeviceFactory<D> factory) throws Exception;

    /** Opens a shared device. */
    @FunctionalInterface
    interface DeviceFactory<D extends SharedDevice> {
        D open(DeviceContext context) throws Exception;
    }
}
