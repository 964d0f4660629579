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

  <!-- The collaboration space shared between robots over MQTT v5 (edu.robotics.space.mqtt): the module
       ICollaborationSpace=edu.robotics.MqttSpace, its topic layout and payloads, and the embedded broker
       (Moquette) for a machine without one. docs/shared-space.md. -->
  <artifactId>robot-space-mqtt</artifactId>
  <name>collaboration space over MQTT</name>

  <dependencies>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-api</artifactId>
    </dependency>
    <dependency>
      <!-- the local store under the shared space is the default space, edu.robotics.DCS -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-runtime</artifactId>
    </dependency>
    <dependency>
      <groupId>com.hivemq</groupId>
      <artifactId>hivemq-mqtt-client</artifactId>
    </dependency>
    <dependency>
      <groupId>io.moquette</groupId>
      <artifactId>moquette-broker</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>

    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-testkit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- the two-robot approach test runs ObjectAdvisor on shared spaces -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-detector</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

</project>
