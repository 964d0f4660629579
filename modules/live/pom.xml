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

  <!-- The live server (edu.robotics.live): the running robot over the Foxglove WebSocket protocol
       (foxglove.websocket.v1) for Foxglove and Lichtblick, on Netty; channels and bytes from the
       flight recorder's ChannelCatalogue; services and parameters over the runtime's LiveControls. -->
  <artifactId>robot-live</artifactId>
  <name>live server (Foxglove WebSocket)</name>

  <dependencies>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-runtime</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-recording</artifactId>
    </dependency>
    <dependency>
      <groupId>io.netty</groupId>
      <artifactId>netty-codec-http</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>

    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-testkit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-runtime</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>
</project>
