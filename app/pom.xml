<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>edu.robotics</groupId>
    <artifactId>robot-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../pom.xml</relativePath>
  </parent>

  <!-- The launcher (java -jar robot.jar ...), its subcommands, and the cross-module end-to-end tests,
       which live in the repository's top-level src/test/. Shades everything into ../robot.jar. -->
  <artifactId>robot-app</artifactId>
  <name>robot launcher and system tests</name>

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
      <groupId>edu.robotics</groupId>
      <artifactId>robot-transport</artifactId>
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
      <artifactId>robot-scanfiles</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-detector</artifactId>
    </dependency>
    <dependency>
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
      <!-- ICollaborationSpace=edu.robotics.MqttSpace and robot.jar space -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-space-mqtt</artifactId>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-live</artifactId>
    </dependency>
    <dependency>
      <!-- robot.jar bench -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-bench</artifactId>
    </dependency>
    <dependency>
      <!-- the replay harness runs modules in a TestSystem -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-testkit</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <dependency>
      <!-- the decode and detect commands print JSON lines -->
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
    </dependency>

    <dependency>
      <!-- fixtures of the command tests: hostile plugin jars (ZipBombs) -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-framework-runtime</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- fixtures of the command tests: vectors, fake devices, synthetic scans -->
      <groupId>edu.robotics</groupId>
      <artifactId>robot-lms200</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-arcos</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-detector</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>edu.robotics</groupId>
      <artifactId>robot-replay</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testSourceDirectory>${project.basedir}/../src/test/java</testSourceDirectory>
    <testResources>
      <testResource>
        <directory>${project.basedir}/../src/test/resources</directory>
      </testResource>
    </testResources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <outputFile>${project.basedir}/../robot.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>edu.robotics.app.Main</mainClass>
                  <manifestEntries>
                    <Implementation-Version>${project.version}</Implementation-Version>
                    <Multi-Release>true</Multi-Release>
                  </manifestEntries>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
