<configuration>
  <!-- Tests log warnings and errors only: expected failures (a module that throws on purpose) stay readable. -->
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder><pattern>%d{HH:mm:ss.SSS} %-5level %logger{20} - %msg%n%ex{short}</pattern></encoder>
  </appender>
  <!-- the MQTT client and the embedded broker are chatty at INFO -->
  <logger name="io.moquette" level="ERROR"/>
  <logger name="io.netty" level="ERROR"/>
  <logger name="edu.robotics.space" level="${space.log:-WARN}"/>
  <root level="WARN"><appender-ref ref="STDERR"/></root>
</configuration>
