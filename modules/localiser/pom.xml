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

  <!-- The localiser: ISensor=edu.robotics.ScanMatcher, correlative scan-to-map matching (docs/localiser.md). -->
  <artifactId>robot-localiser</artifactId>
  <name>localiser</name>

  <dependencies>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-api</artifactId>
    </dependency>

    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-testkit</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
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
