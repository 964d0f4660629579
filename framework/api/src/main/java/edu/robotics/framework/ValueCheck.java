package edu.robotics.framework;

/**
 * A check of a parameter's text beyond its type, attached with {@link ParameterDeclarations#check}: the
 * syntax of an address or a device link, say. The configuration check ({@code --check}) runs it on the
 * configured value and on the default, so a malformed value is reported with its file and line before
 * anything starts. It must only look at the text (no DNS lookups, no files): it runs for every
 * validation. Since API 1.1.
 */
@FunctionalInterface
public interface ValueCheck {
    /**
     * @param value the parameter's text, blanks around it removed
     * @return null when the value is valid, else what is wrong with it and what would be valid (the
     *         caller adds the key and where it was set)
     */
    String problem(String value);
}
