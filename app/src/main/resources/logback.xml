<configuration>
  <!-- Logs go to stderr so that tools writing JSON lines to stdout (decoders, detect) stay machine-readable. -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level %-16logger{16} %msg%n</pattern></encoder>
  </appender>
  <logger name="org.openjdk.jmh" level="WARN"/>
  <!-- the embedded MQTT broker (Moquette) and its Netty: their INFO lines are start-up chatter -->
  <logger name="io.moquette" level="WARN"/>
  <logger name="io.netty" level="WARN"/>
  <root level="INFO"><appender-ref ref="STDERR"/></root>
</configuration>
