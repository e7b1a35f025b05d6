<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RigController" instantiationToken="{b67a951b-8e62-6970-97b3-d763688d046f}" description="Test-sequence controller of the shift robot rig: trapezoidal X-slider pushes, release when the effort turns to assist, rest detection from the measured angle, shift results" version="0.1.0" generationTool="shift_robot 0.1.0" variableNamingConvention="flat">
  <CoSimulation modelIdentifier="RigController" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" canHandleVariableCommunicationStepSize="true" hasEventMode="true" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" providesIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="m [mm]" unit="m" displayUnit="mm"/>
    <Float64Type name="rad [deg]" unit="rad" displayUnit="deg"/>
    <Float64Type name="m/s" unit="m/s"/>
    <Float64Type name="m/s2" unit="m/s2"/>
    <Float64Type name="N.m" unit="N.m"/>
    <Float64Type name="rad/s [deg/s]" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="s" unit="s"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Stage changes: pushes, releases, rest, the end of the sequence"/>
    <Category name="logStatusWarning" description="Calls that returned a warning"/>
    <Category name="logStatusError" description="Calls that returned an error"/>
    <Category name="logStatusFatal" description="Calls that returned a fatal error"/>
    <Category name="logAll" description="Everything"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="12" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous"/>
    <String name="shift_order" valueReference="1" description="Gears in the order they are shifted, each the next toward S (PRNDS)" causality="parameter" variability="fixed" initial="exact">
      <Start value="PRNDS"/>
    </String>
    <Float64 name="H" valueReference="2" description="Height of the actuator carriage above the lever pivot: x = H / tan(phi1)" causality="parameter" variability="fixed" initial="exact" declaredType="m [mm]" min="0" start="0.6779"/>
    <Float64 name="crest_PR" valueReference="3" description="Lever angle of the crest between P and R" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.5861552242124466"/>
    <Float64 name="crest_RN" valueReference="4" description="Lever angle of the crest between R and N" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.4433872913993107"/>
    <Float64 name="crest_ND" valueReference="5" description="Lever angle of the crest between N and D" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.3433799252600354"/>
    <Float64 name="crest_DS" valueReference="6" description="Lever angle of the crest between D and S" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.2349949787111876"/>
    <Float64 name="slider_speed" valueReference="7" description="Speed limit of the X slider&apos;s trapezoidal profile" causality="parameter" variability="fixed" initial="exact" declaredType="m/s" min="0" start="0.04"/>
    <Float64 name="slider_accel" valueReference="8" description="Acceleration limit of the X slider&apos;s trapezoidal profile" causality="parameter" variability="fixed" initial="exact" declaredType="m/s2" min="0" start="1"/>
    <Float64 name="overtravel" valueReference="9" description="The push ends this far past the crest if the release rule has not fired" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="0.03490658503988659"/>
    <Float64 name="release_torque" valueReference="10" description="Release when robot_torque rises above this after the rod met resistance" causality="parameter" variability="fixed" initial="exact" declaredType="N.m" min="0" start="0.1"/>
    <Float64 name="rest_speed" valueReference="11" description="The lever is at rest below this measured speed ..." causality="parameter" variability="fixed" initial="exact" declaredType="rad/s [deg/s]" min="0" start="0.003490658503988659"/>
    <Float64 name="hold_time" valueReference="12" description="... held for this long" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="0.05"/>
    <Float64 name="dwell" valueReference="13" description="Pause with the actuators locked before each push" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="0.1"/>
    <Float64 name="timeout" valueReference="14" description="Longest time a phase may take before the sequence stops with a fault (the characteristic&apos;s sweep: beyond its planned duration)" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="5"/>
    <Boolean name="characteristic" valueReference="15" description="Run the force-travel characteristic instead of the shifts: lead the lever from the first gear of shift_order to characteristic_end at characteristic_rate, never releasing (effort against phi1)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="characteristic_rate" valueReference="16" description="Lever rate of the characteristic&apos;s sweep" causality="parameter" variability="fixed" initial="exact" declaredType="rad/s [deg/s]" min="0" start="0.03490658503988659"/>
    <Float64 name="characteristic_end" valueReference="17" description="Lever angle where the characteristic&apos;s sweep ends: the last gear&apos;s notch" causality="parameter" variability="fixed" initial="exact" declaredType="rad [deg]" min="0" max="3.141592653589793" start="1.1781146983886925"/>
    <Float64 name="phi1" valueReference="100" description="Lever angle (lever encoder)" causality="input" variability="continuous" declaredType="rad [deg]" start="1.5707963267948966"/>
    <Float64 name="joint_angle" valueReference="101" description="Passive-joint angle (joint encoder)" causality="input" variability="continuous" declaredType="rad [deg]" start="3.141592653589793"/>
    <Float64 name="robot_torque" valueReference="102" description="Torque the robot applies to the lever (negative while resisting)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="x" valueReference="200" description="X actuator position command" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="y" valueReference="201" description="Y actuator position command" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Boolean name="locked" valueReference="202" description="Actuators locked (true: passive process)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="stage" valueReference="210" description="Sequence stage: 0 dwell, 1 push, 2 passive, 3 done, 4 fault, 5 sweep (characteristic)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift" valueReference="211" description="The shift under way (1-based)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shifts_done" valueReference="212" description="Shifts completed" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shifts_planned" valueReference="216" description="Shifts the sequence holds, one less than the gears of shift_order (done with fewer shifts_done: the sequence ended early)" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="done" valueReference="213" description="The sequence has ended (done or fault)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="gear" valueReference="214" description="Gear the measured lever angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="effort" valueReference="215" description="Measured shift effort (-robot_torque)" causality="output" variability="continuous" initial="calculated" declaredType="N.m"/>
    <Int32 name="shift1_from" valueReference="300" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift1_to" valueReference="301" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift1_released_at" valueReference="302" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift1_peak_effort" valueReference="303" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift1_displacement" valueReference="304" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift1_rest_angle" valueReference="305" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift1_gear_reached" valueReference="306" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift1_gear_skip" valueReference="307" description="The lever came to rest past the target gear (a gear_reached before it is a fall-back)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift1_settle_time" valueReference="308" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift2_from" valueReference="320" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift2_to" valueReference="321" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift2_released_at" valueReference="322" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift2_peak_effort" valueReference="323" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift2_displacement" valueReference="324" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift2_rest_angle" valueReference="325" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift2_gear_reached" valueReference="326" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift2_gear_skip" valueReference="327" description="The lever came to rest past the target gear (a gear_reached before it is a fall-back)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift2_settle_time" valueReference="328" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift3_from" valueReference="340" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift3_to" valueReference="341" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift3_released_at" valueReference="342" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift3_peak_effort" valueReference="343" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift3_displacement" valueReference="344" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift3_rest_angle" valueReference="345" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift3_gear_reached" valueReference="346" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift3_gear_skip" valueReference="347" description="The lever came to rest past the target gear (a gear_reached before it is a fall-back)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift3_settle_time" valueReference="348" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift4_from" valueReference="360" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift4_to" valueReference="361" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift4_released_at" valueReference="362" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift4_peak_effort" valueReference="363" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift4_displacement" valueReference="364" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift4_rest_angle" valueReference="365" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift4_gear_reached" valueReference="366" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift4_gear_skip" valueReference="367" description="The lever came to rest past the target gear (a gear_reached before it is a fall-back)" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift4_settle_time" valueReference="368" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies="" dependenciesKind=""/>
    <Output valueReference="201" dependencies="" dependenciesKind=""/>
    <Output valueReference="202" dependencies="" dependenciesKind=""/>
    <Output valueReference="210" dependencies="" dependenciesKind=""/>
    <Output valueReference="211" dependencies="" dependenciesKind=""/>
    <Output valueReference="212" dependencies="" dependenciesKind=""/>
    <Output valueReference="216" dependencies="" dependenciesKind=""/>
    <Output valueReference="213" dependencies="" dependenciesKind=""/>
    <Output valueReference="214" dependencies="" dependenciesKind=""/>
    <Output valueReference="215" dependencies="" dependenciesKind=""/>
    <Output valueReference="300" dependencies="" dependenciesKind=""/>
    <Output valueReference="301" dependencies="" dependenciesKind=""/>
    <Output valueReference="302" dependencies="" dependenciesKind=""/>
    <Output valueReference="303" dependencies="" dependenciesKind=""/>
    <Output valueReference="304" dependencies="" dependenciesKind=""/>
    <Output valueReference="305" dependencies="" dependenciesKind=""/>
    <Output valueReference="306" dependencies="" dependenciesKind=""/>
    <Output valueReference="307" dependencies="" dependenciesKind=""/>
    <Output valueReference="308" dependencies="" dependenciesKind=""/>
    <Output valueReference="320" dependencies="" dependenciesKind=""/>
    <Output valueReference="321" dependencies="" dependenciesKind=""/>
    <Output valueReference="322" dependencies="" dependenciesKind=""/>
    <Output valueReference="323" dependencies="" dependenciesKind=""/>
    <Output valueReference="324" dependencies="" dependenciesKind=""/>
    <Output valueReference="325" dependencies="" dependenciesKind=""/>
    <Output valueReference="326" dependencies="" dependenciesKind=""/>
    <Output valueReference="327" dependencies="" dependenciesKind=""/>
    <Output valueReference="328" dependencies="" dependenciesKind=""/>
    <Output valueReference="340" dependencies="" dependenciesKind=""/>
    <Output valueReference="341" dependencies="" dependenciesKind=""/>
    <Output valueReference="342" dependencies="" dependenciesKind=""/>
    <Output valueReference="343" dependencies="" dependenciesKind=""/>
    <Output valueReference="344" dependencies="" dependenciesKind=""/>
    <Output valueReference="345" dependencies="" dependenciesKind=""/>
    <Output valueReference="346" dependencies="" dependenciesKind=""/>
    <Output valueReference="347" dependencies="" dependenciesKind=""/>
    <Output valueReference="348" dependencies="" dependenciesKind=""/>
    <Output valueReference="360" dependencies="" dependenciesKind=""/>
    <Output valueReference="361" dependencies="" dependenciesKind=""/>
    <Output valueReference="362" dependencies="" dependenciesKind=""/>
    <Output valueReference="363" dependencies="" dependenciesKind=""/>
    <Output valueReference="364" dependencies="" dependenciesKind=""/>
    <Output valueReference="365" dependencies="" dependenciesKind=""/>
    <Output valueReference="366" dependencies="" dependenciesKind=""/>
    <Output valueReference="367" dependencies="" dependenciesKind=""/>
    <Output valueReference="368" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="200" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="201" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="202" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="211" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="212" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="213" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 100" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="215" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 102" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="216" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="300" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="301" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="302" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="303" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="304" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="305" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="306" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="307" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="308" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="320" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="321" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="322" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="323" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="324" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="325" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="326" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="327" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="328" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="340" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="341" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="342" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="343" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="344" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="345" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="346" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="347" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="348" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="360" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="361" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="362" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="363" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="364" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="365" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="366" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="367" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="368" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
