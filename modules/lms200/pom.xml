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

  <!-- The SICK LMS200 driver: the sans-IO telegram protocol (edu.robotics.lms200) and the module
       ISensor=edu.robotics.SickLMS200. -->
  <artifactId>robot-lms200</artifactId>
  <name>SICK LMS200 driver</name>

  <dependencies>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-api</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-transport</artifactId>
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
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <plugins>
      <plugin>
        <!-- test fixtures for other artifacts' tests and for module authors: the shared LMS200 vectors, a TCP fake LMS200 and the scripted one behind it -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
            <configuration>
              <includes>
                <include>edu/robotics/lms200/Lms200Vectors*</include>
                <include>edu/robotics/lms200/SpecFrames*</include>
                <include>edu/robotics/lms200/TcpFakeLms200*</include>
                <include>edu/robotics/lms200/SimulatedLms200*</include>
                <include>edu/robotics/lms200/DriverBench*</include>
              </includes>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
