<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>edu.robotics</groupId>
    <artifactId>robot-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>

  <!-- The benchmarks behind 'robot.jar bench' (edu.robotics.bench): JMH and timed loops over the
       framework, MCAP, the detector, the three drivers' protocol cores and replay, one
       name<TAB>value<TAB>unit line per figure. Not a dependency of any module. -->
  <artifactId>robot-bench</artifactId>
  <name>benchmarks</name>

  <dependencies>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-api</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-runtime</artifactId>
    </dependency>
    <dependency>
      <!-- the replay benchmark runs modules in a TestSystem -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-testkit</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-lms200</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-arcos</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-hokuyo</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-detector</artifactId>
    </dependency>
    <dependency>
      <!-- the latency benchmarks run the wanderer's reflexes -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-behaviours</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-mcap</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-recording</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-replay</artifactId>
    </dependency>
    <dependency>
      <!-- the shared space over MQTT: latency and throughput through Mosquitto and the embedded broker -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-space-mqtt</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-live</artifactId>
    </dependency>
    <dependency>
      <!-- the bench subcommand -->
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <dependency>
      <!-- the latency benchmarks hold a pseudo-terminal's master side in-process (posix_openpt) -->
      <groupId>net.java.dev.jna</groupId>
      <artifactId>jna</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <scope>provided</scope>
    </dependency>


    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <annotationProcessorPaths>
            <path>
              <groupId>org.openjdk.jmh</groupId>
              <artifactId>jmh-generator-annprocess</artifactId>
              <version>${jmh.version}</version>
            </path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
