<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <groupId>io.github.rayo</groupId>
  <artifactId>rayo</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>jar</packaging>

  <name>rayo</name>
  <description>A Java ray-tracing library for computer-graphics courses.</description>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <junit.version>5.14.2</junit.version>
    <vecmath.version>1.5.2</vecmath.version>
    <joml.version>1.10.8</joml.version>
    <jmh.version>1.37</jmh.version>
    <jackson.version>2.23.0</jackson.version>
    <picocli.version>4.7.7</picocli.version>
    <progressbar.version>0.10.2</progressbar.version>
  </properties>

  <!--
    The core packages need nothing but the JDK at run time. Jackson is used only by rayo.io (the
    scene-file reader; an architecture test keeps it there) and is a static requirement of the
    module. picocli and progressbar serve only the command-line renderer, rayo.render.Render:
    they are optional, so a project that depends on rayo does not inherit them, and the module
    descriptor reads them with "requires static" (an architecture test keeps them in
    rayo.render). Every other dependency is test scope.
  -->
  <dependencies>
    <dependency>
      <!-- JSON for rayo.io.SceneReader: a well-kept parser instead of a hand-written one. -->
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
      <version>${jackson.version}</version>
    </dependency>
    <dependency>
      <!-- Command-line options, help and errors of rayo.render.Render. -->
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
      <version>${picocli.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <!-- The terminal progress bar of rayo.render.Render (brings jline-terminal). -->
      <groupId>me.tongfei</groupId>
      <artifactId>progressbar</artifactId>
      <version>${progressbar.version}</version>
      <optional>true</optional>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <version>${junit.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- The course's reference implementation: differential tests and benchmarks. -->
      <groupId>javax.vecmath</groupId>
      <artifactId>vecmath</artifactId>
      <version>${vecmath.version}</version>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- The fastest Java peer: benchmarks. -->
      <groupId>org.joml</groupId>
      <artifactId>joml</artifactId>
      <version>${joml.version}</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
      </resource>
      <resource>
        <!-- Only these files get ${project.version} and the like filled in (the renderer's version). -->
        <directory>src/main/filtered-resources</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-resources-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-install-plugin</artifactId>
          <version>3.1.3</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-clean-plugin</artifactId>
          <version>3.4.0</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>exec-maven-plugin</artifactId>
          <version>3.6.4</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-source-plugin</artifactId>
          <version>3.4.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-javadoc-plugin</artifactId>
          <version>3.12.0</version>
        </plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <plugin>
        <!--
          Command-line programs. The plugin-level configuration is the default of every
          exec:java run: mvn -q compile exec:java renders scenes/showcase.json to showcase.png
          (rayo.render.Render; other arguments go in exec.args, for example
          -Dexec.args="scenes/meshes.json -o meshes.png", options as in Render's help).
          Each other program is a named execution: mvn -q compile exec:java@lecture-scene
          writes the lecture's 1278-object OBJ scene to scenes/lecture/lecture.obj
          (rayo.io.LectureScene; about 30 MB, not in the repository).
        -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <version>3.6.4</version>
        <configuration>
          <mainClass>rayo.render.Render</mainClass>
        </configuration>
        <executions>
          <execution>
            <id>lecture-scene</id>
            <goals>
              <goal>java</goal>
            </goals>
            <configuration>
              <mainClass>rayo.io.LectureScene</mainClass>
              <arguments>
                <argument>${project.basedir}/scenes/lecture/lecture.obj</argument>
              </arguments>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!--
          The tutorial's programs (examples/src/main/java, docs/tutorial.md) and their tests
          (examples/src/test/java) are compiled and run with the tests, so every step is checked
          on each build; they are not part of the library or of its jars.
        -->
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>build-helper-maven-plugin</artifactId>
        <version>3.6.0</version>
        <executions>
          <execution>
            <id>tutorial-examples</id>
            <phase>generate-test-sources</phase>
            <goals>
              <goal>add-test-source</goal>
            </goals>
            <configuration>
              <sources>
                <source>${project.basedir}/examples/src/main/java</source>
                <source>${project.basedir}/examples/src/test/java</source>
              </sources>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <compilerArgs>
            <arg>-Xlint:all</arg>
          </compilerArgs>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <!-- Tests run on the class path: vecmath has no module descriptor. -->
          <useModulePath>false</useModulePath>
          <!--
            The XML reports name a test by its display name, so that the contract's dynamic tests
            read "contract trs · t agrees with the reference", not "primitiveContract()[60]".
          -->
          <statelessTestsetReporter implementation="org.apache.maven.plugin.surefire.extensions.junit5.JUnit5Xml30StatelessReporter">
            <usePhrasedTestCaseMethodName>true</usePhrasedTestCaseMethodName>
          </statelessTestsetReporter>
          <systemPropertyVariables>
            <rayo.expectVector>false</rayo.expectVector>
          </systemPropertyVariables>
        </configuration>
        <executions>
          <!--
            The walks have two paths (rayo.geometry.Acceleration): the default execution runs the
            scalar binary walk, this one runs every test that reaches a BVH again with the Vector
            API module, so the vector walk meets the same brute-force, watertightness and Embree
            checks: the 8-wide tree, asked for with -Drayo.vector.width=8, its boxes tested in floats
            (one 256-bit operation; the default, so this run leaves -Drayo.vector.floatBoxes unset and
            AccelerationTest checks that it is floats: on AVX2 since stop 23, on AVX-512 since stop 29).
            The rays the float test cannot take (extreme origins or directions) go through the
            double walk here too.
          -->
          <execution>
            <id>vector-walk</id>
            <goals>
              <goal>test</goal>
            </goals>
            <configuration>
              <argLine>--add-modules jdk.incubator.vector</argLine>
              <reportsDirectory>${project.build.directory}/surefire-reports-vector</reportsDirectory>
              <includes>
                <include>rayo/geometry/**/*Test.java</include>
                <include>rayo/scene/**/*Test.java</include>
                <include>rayo/io/**/*Test.java</include>
                <include>rayo/render/**/*Test.java</include>
              </includes>
              <systemPropertyVariables>
                <rayo.expectVector>true</rayo.expectVector>
                <rayo.vector.width>8</rayo.vector.width>
                <rayo.expectWidth>8</rayo.expectWidth>
              </systemPropertyVariables>
            </configuration>
          </execution>
          <!--
            The 8-wide tree with its boxes tested in doubles (-Drayo.vector.floatBoxes=false: the
            AVX-512 default until stop 29, and the walk of the rays the float test cannot take),
            through the geometry and scene tests. Native with 512-bit vectors; on
            an AVX2 machine the Vector API emulates the 8-double operations lane by lane: the same
            arithmetic, slower, and the walk is still checked.
          -->
          <execution>
            <id>vector-walk-8-doubles</id>
            <goals>
              <goal>test</goal>
            </goals>
            <configuration>
              <argLine>--add-modules jdk.incubator.vector</argLine>
              <reportsDirectory>${project.build.directory}/surefire-reports-vector-8-doubles</reportsDirectory>
              <includes>
                <include>rayo/geometry/**/*Test.java</include>
                <include>rayo/scene/**/*Test.java</include>
              </includes>
              <systemPropertyVariables>
                <rayo.expectVector>true</rayo.expectVector>
                <rayo.vector.width>8</rayo.vector.width>
                <rayo.vector.floatBoxes>false</rayo.vector.floatBoxes>
                <rayo.expectWidth>8</rayo.expectWidth>
              </systemPropertyVariables>
            </configuration>
          </execution>
          <!--
            The other wide walk: the 4-wide tree (an AVX2 laptop's), asked for with
            -Drayo.vector.width=4, through the geometry and scene tests, so that both widths are
            checked on any machine that runs the build (before stop 14 the execution above took
            the machine's own width, so an AVX2 machine checked the 4-wide walk twice and the
            8-wide one never).
          -->
          <execution>
            <id>vector-walk-4</id>
            <goals>
              <goal>test</goal>
            </goals>
            <configuration>
              <argLine>--add-modules jdk.incubator.vector</argLine>
              <reportsDirectory>${project.build.directory}/surefire-reports-vector-4</reportsDirectory>
              <includes>
                <include>rayo/geometry/**/*Test.java</include>
                <include>rayo/scene/**/*Test.java</include>
              </includes>
              <systemPropertyVariables>
                <rayo.expectVector>true</rayo.expectVector>
                <rayo.vector.width>4</rayo.vector.width>
                <rayo.expectWidth>4</rayo.expectWidth>
              </systemPropertyVariables>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!--
          The grading contract, rayo.geometry.contract from src/test/java, published beside the
          library as rayo-VERSION-tests.jar (classifier "tests", type test-jar), so that another
          project can run it against its own Primitive: see "Grading a student's primitive" in
          the README. Only the contract goes in, not rayo's own tests.
        -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <id>grading-contract</id>
            <goals>
              <goal>test-jar</goal>
            </goals>
            <configuration>
              <includes>
                <include>rayo/geometry/contract/**</include>
              </includes>
              <excludes>
                <exclude>**/*Test.class</exclude>
                <exclude>**/*Test$*.class</exclude>
              </excludes>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!--
          Sources for IDEs: rayo-VERSION-sources.jar (the library) and rayo-VERSION-test-sources.jar
          (the grading contract only, the classes of the tests jar). Bound to package, so mvn test
          stays as fast as before and mvn install publishes them.
        -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <executions>
          <execution>
            <id>sources</id>
            <goals>
              <goal>jar-no-fork</goal>
            </goals>
          </execution>
          <execution>
            <id>grading-contract-sources</id>
            <goals>
              <goal>test-jar-no-fork</goal>
            </goals>
            <configuration>
              <excludeResources>true</excludeResources>
              <includes>
                <include>rayo/geometry/contract/**</include>
              </includes>
              <excludes>
                <exclude>**/*Test.java</exclude>
              </excludes>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!--
          Javadoc for IDEs: rayo-VERSION-javadoc.jar (the exported packages) and
          rayo-VERSION-test-javadoc.jar (the grading contract), at package like the sources.
          Doclint checks every comment (all groups: missing tags, HTML, references, syntax);
          an error fails the jar. CI fails on a warning too: the doclint profile below.
        -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <configuration>
          <doclint>all</doclint>
          <quiet>true</quiet>
        </configuration>
        <executions>
          <execution>
            <id>javadoc</id>
            <goals>
              <goal>jar</goal>
            </goals>
          </execution>
          <execution>
            <id>grading-contract-javadoc</id>
            <goals>
              <goal>test-jar</goal>
            </goals>
            <configuration>
              <!-- Not yet doclint-clean (javadoc -Xdoclint:all reports missing tags in the contract). -->
              <doclint>none</doclint>
              <sourceFileIncludes>
                <sourceFileInclude>rayo/geometry/contract/*.java</sourceFileInclude>
              </sourceFileIncludes>
              <sourceFileExcludes>
                <sourceFileExclude>**/*Test.java</sourceFileExclude>
              </sourceFileExcludes>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

  <profiles>
    <!--
      The Javadoc check of CI (.ci/run): mvn -B -Pdoclint compile javadoc:javadoc runs javadoc
      with -Xdoclint:all over the module's exported packages (what javadoc documents of a module)
      and .ci/run fails on any warning in its log (but the incubator module's) as on an error, so a public member added without its @param,
      @return or @throws, or a broken {@link}, fails the build. Nothing is excluded. The compile
      is needed: the plugin finds the module descriptor among the compiled classes. Without -q,
      so that the log shows the warnings (Maven's -q hides them and prints only that there were some).
    -->
    <profile>
      <id>doclint</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-javadoc-plugin</artifactId>
            <configuration>
              <doclint>all</doclint>
              <!--
                Warnings are counted by .ci/run from the log: javadoc always warns "using incubating
                module(s): jdk.incubator.vector" for the optional Vector API module the descriptor
                reads (no option of JDK 17's javadoc silences it), and that one warning is expected.
              -->
              <failOnWarnings>false</failOnWarnings>
              <failOnError>true</failOnError>
              <additionalOptions>
                <!-- Report every warning, not javadoc's default first 100. -->
                <additionalOption>-Xmaxwarns 10000</additionalOption>
              </additionalOptions>
              <!--
                Defeats the plugin's up-to-date check, which cannot be turned off: it compares the
                command line and the source directories' times, not the files', so after one clean
                run an edited comment would be skipped, not checked. The build time (an unused
                system property of the javadoc tool's JVM) makes every run's command line differ.
              -->
              <additionalJOption>-J-Drayo.doclint.run=${maven.build.timestamp}</additionalJOption>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!--
      Full-scale checks: mvn -B test -Pfull. The randomised differential, watertightness and
      fuzzing tests run their full case counts (10⁶ and more, see rayo.testing.Scale); the
      default build runs a seeded sample of each.
    -->
    <profile>
      <id>full</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-surefire-plugin</artifactId>
            <configuration>
              <systemPropertyVariables>
                <rayo.full>true</rayo.full>
              </systemPropertyVariables>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!--
      Benchmarks: mvn -Pjmh package -DskipTests && java -jar target/benchmarks.jar
      The profile compiles src/jmh/java beside the main sources (on the class path, so the
      module descriptor is left out) in its own directory target/jmh-build, puts JMH, vecmath
      and JOML on the compile path, and shades everything into the runnable
      target/benchmarks.jar. Without -Pjmh none of this runs and the library jar stays free
      of dependencies and of benchmark classes.
    -->
    <profile>
      <id>jmh</id>
      <properties>
        <!-- The benchmark build publishes nothing: no sources or javadoc jars of benchmark code. -->
        <maven.source.skip>true</maven.source.skip>
        <maven.javadoc.skip>true</maven.javadoc.skip>
      </properties>
      <dependencies>
        <dependency>
          <groupId>org.openjdk.jmh</groupId>
          <artifactId>jmh-core</artifactId>
          <version>${jmh.version}</version>
        </dependency>
        <dependency>
          <groupId>javax.vecmath</groupId>
          <artifactId>vecmath</artifactId>
          <version>${vecmath.version}</version>
          <scope>compile</scope>
        </dependency>
        <dependency>
          <groupId>org.joml</groupId>
          <artifactId>joml</artifactId>
          <version>${joml.version}</version>
          <scope>compile</scope>
        </dependency>
        <dependency>
          <groupId>org.openjdk.jol</groupId>
          <artifactId>jol-core</artifactId>
          <version>0.17</version>
        </dependency>
      </dependencies>
      <build>
        <!-- Its own build directory, so benchmark classes never mix with the library's. -->
        <directory>${project.basedir}/target/jmh-build</directory>
        <plugins>
          <plugin>
            <!-- The library's sources without module-info.java, so that the benchmarks are compiled on the
                 class path (javac would otherwise find the module descriptor through the source path). -->
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-resources-plugin</artifactId>
            <executions>
              <execution>
                <id>copy-main-sources-for-jmh</id>
                <phase>generate-sources</phase>
                <goals>
                  <goal>copy-resources</goal>
                </goals>
                <configuration>
                  <outputDirectory>${project.build.directory}/main-sources</outputDirectory>
                  <resources>
                    <resource>
                      <directory>src/main/java</directory>
                      <excludes>
                        <exclude>module-info.java</exclude>
                      </excludes>
                    </resource>
                  </resources>
                </configuration>
              </execution>
            </executions>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-compiler-plugin</artifactId>
            <configuration>
              <compileSourceRoots combine.self="override">
                <compileSourceRoot>${project.build.directory}/main-sources</compileSourceRoot>
                <compileSourceRoot>${project.basedir}/src/jmh/java</compileSourceRoot>
              </compileSourceRoots>
              <!-- SimdBenchmark uses the Vector API; only the benchmarks need the incubator module. -->
              <compilerArgs combine.children="append">
                <arg>--add-modules</arg>
                <arg>jdk.incubator.vector</arg>
              </compilerArgs>
              <annotationProcessorPaths>
                <path>
                  <groupId>org.openjdk.jmh</groupId>
                  <artifactId>jmh-generator-annprocess</artifactId>
                  <version>${jmh.version}</version>
                </path>
              </annotationProcessorPaths>
            </configuration>
          </plugin>
          <plugin>
            <groupId>org.apache.maven.plugins</groupId>
            <artifactId>maven-shade-plugin</artifactId>
            <version>3.6.0</version>
            <executions>
              <execution>
                <phase>package</phase>
                <goals>
                  <goal>shade</goal>
                </goals>
                <configuration>
                  <outputFile>${project.basedir}/target/benchmarks.jar</outputFile>
                  <createDependencyReducedPom>false</createDependencyReducedPom>
                  <artifactSet>
                    <!-- The command-line renderer's tools: no benchmark needs them. -->
                    <excludes>
                      <exclude>info.picocli:*</exclude>
                      <exclude>me.tongfei:*</exclude>
                      <exclude>org.jline:*</exclude>
                    </excludes>
                  </artifactSet>
                  <transformers>
                    <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                      <mainClass>org.openjdk.jmh.Main</mainClass>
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
    </profile>
  </profiles>
</project>
