<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RigController" instantiationToken="{999a6b16-1c34-7cf4-c89e-2f4370b7acad}" description="Test-sequence controller of the shift robot rig: trapezoidal X-slider pushes, release when the effort turns to assist, rest detection from the measured angle, shift results" version="0.1.0" generationTool="shift_robot 0.1.0" variableNamingConvention="flat">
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
    <Float64 name="timeout" valueReference="14" description="Longest time a phase may take before the sequence stops with a fault" causality="parameter" variability="fixed" initial="exact" declaredType="s" min="0" start="5"/>
    <Float64 name="phi1" valueReference="100" description="Lever angle (lever encoder)" causality="input" variability="continuous" declaredType="rad [deg]" start="1.5707963267948966"/>
    <Float64 name="joint_angle" valueReference="101" description="Passive-joint angle (joint encoder)" causality="input" variability="continuous" declaredType="rad [deg]" start="3.141592653589793"/>
    <Float64 name="robot_torque" valueReference="102" description="Torque the robot applies to the lever (negative while resisting)" causality="input" variability="continuous" declaredType="N.m" start="0"/>
    <Float64 name="x" valueReference="200" description="X actuator position command" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Float64 name="y" valueReference="201" description="Y actuator position command" causality="output" variability="continuous" initial="calculated" declaredType="m [mm]"/>
    <Boolean name="locked" valueReference="202" description="Actuators locked (true: passive process)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="stage" valueReference="210" description="Sequence stage: 0 dwell, 1 push, 2 passive, 3 done, 4 fault" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift" valueReference="211" description="The shift under way (1-based)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shifts_done" valueReference="212" description="Shifts completed" causality="output" variability="discrete" initial="calculated"/>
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
    <Boolean name="shift1_gear_skip" valueReference="307" description="The lever came to rest in a gear other than the target" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift1_settle_time" valueReference="308" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift2_from" valueReference="320" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift2_to" valueReference="321" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift2_released_at" valueReference="322" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift2_peak_effort" valueReference="323" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift2_displacement" valueReference="324" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift2_rest_angle" valueReference="325" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift2_gear_reached" valueReference="326" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift2_gear_skip" valueReference="327" description="The lever came to rest in a gear other than the target" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift2_settle_time" valueReference="328" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift3_from" valueReference="340" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift3_to" valueReference="341" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift3_released_at" valueReference="342" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift3_peak_effort" valueReference="343" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift3_displacement" valueReference="344" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift3_rest_angle" valueReference="345" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift3_gear_reached" valueReference="346" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift3_gear_skip" valueReference="347" description="The lever came to rest in a gear other than the target" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift3_settle_time" valueReference="348" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
    <Int32 name="shift4_from" valueReference="360" description="Gear the shift starts from (0 = P ... 4 = S; -1 before the shift ends)" causality="output" variability="discrete" initial="calculated"/>
    <Int32 name="shift4_to" valueReference="361" description="Target gear of the shift" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift4_released_at" valueReference="362" description="Lever angle at which the actuators stopped (release)" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift4_peak_effort" valueReference="363" description="Largest resistance the rod met in the push (-robot_torque)" causality="output" variability="discrete" initial="calculated" declaredType="N.m"/>
    <Float64 name="shift4_displacement" valueReference="364" description="Shift displacement: passive-joint travel from release to rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Float64 name="shift4_rest_angle" valueReference="365" description="Lever angle at rest" causality="output" variability="discrete" initial="calculated" declaredType="rad [deg]"/>
    <Int32 name="shift4_gear_reached" valueReference="366" description="Gear the measured rest angle lies in" causality="output" variability="discrete" initial="calculated"/>
    <Boolean name="shift4_gear_skip" valueReference="367" description="The lever came to rest in a gear other than the target" causality="output" variability="discrete" initial="calculated"/>
    <Float64 name="shift4_settle_time" valueReference="368" description="From release until the lever was at rest (s)" causality="output" variability="discrete" initial="calculated" declaredType="s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies=""/>
    <Output valueReference="201" dependencies=""/>
    <Output valueReference="202" dependencies=""/>
    <Output valueReference="210" dependencies=""/>
    <Output valueReference="211" dependencies=""/>
    <Output valueReference="212" dependencies=""/>
    <Output valueReference="213" dependencies=""/>
    <Output valueReference="214" dependencies=""/>
    <Output valueReference="215" dependencies=""/>
    <Output valueReference="300" dependencies=""/>
    <Output valueReference="301" dependencies=""/>
    <Output valueReference="302" dependencies=""/>
    <Output valueReference="303" dependencies=""/>
    <Output valueReference="304" dependencies=""/>
    <Output valueReference="305" dependencies=""/>
    <Output valueReference="306" dependencies=""/>
    <Output valueReference="307" dependencies=""/>
    <Output valueReference="308" dependencies=""/>
    <Output valueReference="320" dependencies=""/>
    <Output valueReference="321" dependencies=""/>
    <Output valueReference="322" dependencies=""/>
    <Output valueReference="323" dependencies=""/>
    <Output valueReference="324" dependencies=""/>
    <Output valueReference="325" dependencies=""/>
    <Output valueReference="326" dependencies=""/>
    <Output valueReference="327" dependencies=""/>
    <Output valueReference="328" dependencies=""/>
    <Output valueReference="340" dependencies=""/>
    <Output valueReference="341" dependencies=""/>
    <Output valueReference="342" dependencies=""/>
    <Output valueReference="343" dependencies=""/>
    <Output valueReference="344" dependencies=""/>
    <Output valueReference="345" dependencies=""/>
    <Output valueReference="346" dependencies=""/>
    <Output valueReference="347" dependencies=""/>
    <Output valueReference="348" dependencies=""/>
    <Output valueReference="360" dependencies=""/>
    <Output valueReference="361" dependencies=""/>
    <Output valueReference="362" dependencies=""/>
    <Output valueReference="363" dependencies=""/>
    <Output valueReference="364" dependencies=""/>
    <Output valueReference="365" dependencies=""/>
    <Output valueReference="366" dependencies=""/>
    <Output valueReference="367" dependencies=""/>
    <Output valueReference="368" dependencies=""/>
    <InitialUnknown valueReference="200"/>
    <InitialUnknown valueReference="201"/>
    <InitialUnknown valueReference="202"/>
    <InitialUnknown valueReference="210"/>
    <InitialUnknown valueReference="211"/>
    <InitialUnknown valueReference="212"/>
    <InitialUnknown valueReference="213"/>
    <InitialUnknown valueReference="214"/>
    <InitialUnknown valueReference="215"/>
    <InitialUnknown valueReference="300"/>
    <InitialUnknown valueReference="301"/>
    <InitialUnknown valueReference="302"/>
    <InitialUnknown valueReference="303"/>
    <InitialUnknown valueReference="304"/>
    <InitialUnknown valueReference="305"/>
    <InitialUnknown valueReference="306"/>
    <InitialUnknown valueReference="307"/>
    <InitialUnknown valueReference="308"/>
    <InitialUnknown valueReference="320"/>
    <InitialUnknown valueReference="321"/>
    <InitialUnknown valueReference="322"/>
    <InitialUnknown valueReference="323"/>
    <InitialUnknown valueReference="324"/>
    <InitialUnknown valueReference="325"/>
    <InitialUnknown valueReference="326"/>
    <InitialUnknown valueReference="327"/>
    <InitialUnknown valueReference="328"/>
    <InitialUnknown valueReference="340"/>
    <InitialUnknown valueReference="341"/>
    <InitialUnknown valueReference="342"/>
    <InitialUnknown valueReference="343"/>
    <InitialUnknown valueReference="344"/>
    <InitialUnknown valueReference="345"/>
    <InitialUnknown valueReference="346"/>
    <InitialUnknown valueReference="347"/>
    <InitialUnknown valueReference="348"/>
    <InitialUnknown valueReference="360"/>
    <InitialUnknown valueReference="361"/>
    <InitialUnknown valueReference="362"/>
    <InitialUnknown valueReference="363"/>
    <InitialUnknown valueReference="364"/>
    <InitialUnknown valueReference="365"/>
    <InitialUnknown valueReference="366"/>
    <InitialUnknown valueReference="367"/>
    <InitialUnknown valueReference="368"/>
  </ModelStructure>
</fmiModelDescription>
