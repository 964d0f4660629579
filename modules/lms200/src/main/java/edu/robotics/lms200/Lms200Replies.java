package edu.robotics.lms200;

import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;

/**
 * Decoders for the LMS-to-host telegrams (spec §5.2, §7-§16) and the reply types that have no class
 * of their own. {@link #decode} dispatches on the reply code; a telegram whose layout does not
 * match its code, or that is shorter than its type's minimum {@link #minimumLength}, raises
 * {@link TelegramFormatException} and nothing else, whatever its bytes.
 */
public final class Lms200Replies {
    public static final int MODE_SWITCH = 0xA0;
    public static final int VARIANT = 0xBB;
    public static final int TYPE = 0xBA;
    public static final int POWER_ON = 0x90;
    public static final int RESET_ACK = 0x91;
    public static final int REJECTED = 0x92;
    public static final int CONFIGURATION = 0xF4;
    public static final int CONFIGURATION_WRITTEN = 0xF7;
    public static final int ERRORS = 0xB2;

    private Lms200Replies() {
    }

    /**
     * Decodes a device telegram.
     *
     * @param mode the measuring mode the device is configured with, needed to split B0h values
     */
    public static Lms200Reply decode(Telegram t, MeasuringMode mode) {
        int minimum = minimumLength(t.code());
        if (t.length() < minimum) {
            throw new TelegramFormatException(String.format("%02Xh is too short: LEN %d, at least %d", t.code(),
                    t.length(), minimum));
        }
        return switch (t.code()) {
            case MeasuredValues.CODE -> MeasuredValues.decode(t, mode);
            case MeanSubrangeValues.CODE -> MeanSubrangeValues.decode(t, mode);
            case StatusBlock.CODE -> StatusBlock.decode(t);
            case MODE_SWITCH -> {
                expectLength(t, 3, "A0h");
                yield new ModeSwitch(t.u8(1), t.status());
            }
            case VARIANT -> {
                expectLength(t, 7, "BBh");
                yield new Variant(t.u8(1) == 1, t.u16(2), t.u16(4), t.status());
            }
            case TYPE -> new TypeString(text(t), t.status());
            case POWER_ON -> new PowerOn(text(t), t.status());
            case RESET_ACK -> {
                expectLength(t, 2, "91h");
                yield new ResetAcknowledged(t.status());
            }
            case REJECTED -> {
                expectLength(t, 2, "92h");
                yield new CommandRejected(t.status());
            }
            case CONFIGURATION -> new Configuration(ConfigurationBlock.of(t.payloadRange(1, t.length() - 1)),
                    t.status());
            case CONFIGURATION_WRITTEN -> new ConfigurationWritten(t.u8(1) == 1,
                    ConfigurationBlock.of(t.payloadRange(2, t.length() - 1)), t.status());
            case ERRORS -> {
                if (t.length() % 2 != 0) {
                    throw new TelegramFormatException("B2h holds (type, number) pairs: LEN must be even, not "
                            + t.length());
                }
                List<DeviceError> errors = new ArrayList<>();
                for (int i = 1; i + 1 < t.length() - 1; i += 2) {
                    errors.add(new DeviceError(t.u8(i), t.u8(i + 1)));
                }
                yield new ErrorList(List.copyOf(errors), t.status());
            }
            default -> new Other(t);
        };
    }

    /**
     * The smallest LEN a device telegram with this reply code can have: every reply holds at least its
     * code and the status byte (2), and each type its fixed fields.
     */
    public static int minimumLength(int code) {
        return switch (code) {
            case MODE_SWITCH -> 3;
            case VARIANT -> 7;
            case MeasuredValues.CODE -> 4;
            case MeanSubrangeValues.CODE -> MeanSubrangeValues.MIN_LENGTH;
            case StatusBlock.CODE -> StatusBlock.LENGTH;
            case CONFIGURATION -> 9;
            case CONFIGURATION_WRITTEN -> 10;
            default -> 2;
        };
    }

    private static void expectLength(Telegram t, int len, String what) {
        if (t.length() != len) {
            throw new TelegramFormatException(what + " has LEN " + len + ", not " + t.length());
        }
    }

    private static String text(Telegram t) {
        return new String(t.payloadRange(1, t.length() - 1), StandardCharsets.US_ASCII);
    }

    /**
     * A0h: reply to a 20h mode or baud switch.
     *
     * @param result 0 = switched; 1 = wrong password or fault (TL lists 01h twice; RL uses 02h for a fault)
     */
    public record ModeSwitch(int result, int status) implements Lms200Reply {
        public boolean ok() {
            return result == 0;
        }

        @Override
        public int code() {
            return MODE_SWITCH;
        }
    }

    /**
     * BBh: reply to a 3Bh variant switch.
     *
     * @param accepted           01h = the new variant is active; 00h = refused, the previous one still is
     * @param angleDeg           the variant now active: angle in degrees
     * @param resolutionCentiDeg and resolution in 1/100 deg
     */
    public record Variant(boolean accepted, int angleDeg, int resolutionCentiDeg, int status) implements Lms200Reply {
        public Optional<ScanVariant> variant() {
            return ScanVariant.of(angleDeg, resolutionCentiDeg);
        }

        @Override
        public int code() {
            return VARIANT;
        }
    }

    /** BAh: the type string, e.g. {@code "LMS200;301063;V02.10 "}. */
    public record TypeString(String type, int status) implements Lms200Reply {
        @Override
        public int code() {
            return TYPE;
        }
    }

    /** 90h: the unsolicited power-on message with the type string (after power-on or a reset). */
    public record PowerOn(String type, int status) implements Lms200Reply {
        @Override
        public int code() {
            return POWER_ON;
        }
    }

    /** 91h: reset acknowledged. */
    public record ResetAcknowledged(int status) implements Lms200Reply {
        @Override
        public int code() {
            return RESET_ACK;
        }
    }

    /** 92h: a correctly framed command that is unknown or not allowed now. */
    public record CommandRejected(int status) implements Lms200Reply {
        @Override
        public int code() {
            return REJECTED;
        }
    }

    /** F4h: the configuration block read with 74h. */
    public record Configuration(ConfigurationBlock block, int status) implements Lms200Reply {
        @Override
        public int code() {
            return CONFIGURATION;
        }
    }

    /** F7h: reply to a 77h configuration write; {@code block} is the configuration now in force. */
    public record ConfigurationWritten(boolean accepted, ConfigurationBlock block, int status) implements Lms200Reply {
        @Override
        public int code() {
            return CONFIGURATION_WRITTEN;
        }
    }

    /**
     * One B2h entry.
     *
     * @param type   0 none, 1 info, 2 warning, 3 error, 4 fatal; bit 7 set = no longer current
     * @param number the error number
     */
    public record DeviceError(int type, int number) {
        /** Whether the error still applies (bit 7 of the type clear). */
        public boolean current() {
            return (type & 0x80) == 0;
        }

        /** Severity 0..4 without the "no longer current" bit. */
        public int severity() {
            return type & 0x7F;
        }
    }

    /** B2h: the error and test message list. */
    public record ErrorList(List<DeviceError> errors, int status) implements Lms200Reply {
        @Override
        public int code() {
            return ERRORS;
        }
    }

    /** Any other reply, kept verbatim. */
    public record Other(Telegram telegram) implements Lms200Reply {
        @Override
        public int code() {
            return telegram.code();
        }

        @Override
        public int status() {
            return telegram.status();
        }
    }
}
