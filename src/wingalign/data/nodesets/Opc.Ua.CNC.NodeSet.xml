<?xml version="1.0" encoding="utf-8" ?>
<!--
 * Copyright (c) 2005-2021 The OPC Foundation, Inc. All rights reserved.
 *
 * OPC Foundation MIT License 1.00
 * 
 * Permission is hereby granted, free of charge, to any person
 * obtaining a copy of this software and associated documentation
 * files (the "Software"), to deal in the Software without
 * restriction, including without limitation the rights to use,
 * copy, modify, merge, publish, distribute, sublicense, and/or sell
 * copies of the Software, and to permit persons to whom the
 * Software is furnished to do so, subject to the following
 * conditions:
 * 
 * The above copyright notice and this permission notice shall be
 * included in all copies or substantial portions of the Software.
 * THE SOFTWARE IS PROVIDED "AS IS", WITHOUT WARRANTY OF ANY KIND,
 * EXPRESS OR IMPLIED, INCLUDING BUT NOT LIMITED TO THE WARRANTIES
 * OF MERCHANTABILITY, FITNESS FOR A PARTICULAR PURPOSE AND
 * NONINFRINGEMENT. IN NO EVENT SHALL THE AUTHORS OR COPYRIGHT
 * HOLDERS BE LIABLE FOR ANY CLAIM, DAMAGES OR OTHER LIABILITY,
 * WHETHER IN AN ACTION OF CONTRACT, TORT OR OTHERWISE, ARISING
 * FROM, OUT OF OR IN CONNECTION WITH THE SOFTWARE OR THE USE OR
 * OTHER DEALINGS IN THE SOFTWARE.
 *
 * The complete license agreement can be found here:
 * http://opcfoundation.org/License/MIT/1.00/
-->

<UANodeSet xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xmlns:xsd="http://www.w3.org/2001/XMLSchema" xmlns="http://opcfoundation.org/UA/2011/03/UANodeSet.xsd">
  <NamespaceUris>
    <Uri>http://opcfoundation.org/UA/CNC</Uri>
  </NamespaceUris>
  <Models>
    <Model ModelUri="http://opcfoundation.org/UA/CNC" Version="1.0.0" PublicationDate="2017-06-19T16:01:03Z">
      <RequiredModel ModelUri="http://opcfoundation.org/UA/" Version="1.03" PublicationDate="2016-04-15T00:00:00Z" />
    </Model>
  </Models>
  <Aliases>
    <Alias Alias="Boolean">i=1</Alias>
    <Alias Alias="UInt32">i=7</Alias>
    <Alias Alias="Double">i=11</Alias>
    <Alias Alias="String">i=12</Alias>
    <Alias Alias="ByteString">i=15</Alias>
    <Alias Alias="NodeId">i=17</Alias>
    <Alias Alias="LocalizedText">i=21</Alias>
    <Alias Alias="Organizes">i=35</Alias>
    <Alias Alias="HasModellingRule">i=37</Alias>
    <Alias Alias="HasEncoding">i=38</Alias>
    <Alias Alias="HasDescription">i=39</Alias>
    <Alias Alias="HasTypeDefinition">i=40</Alias>
    <Alias Alias="GeneratesEvent">i=41</Alias>
    <Alias Alias="HasSubtype">i=45</Alias>
    <Alias Alias="HasProperty">i=46</Alias>
    <Alias Alias="HasComponent">i=47</Alias>
    <Alias Alias="Range">i=884</Alias>
    <Alias Alias="EUInformation">i=887</Alias>
    <Alias Alias="EnumValueType">i=7594</Alias>
    <Alias Alias="CncSpindleTurnDirection">ns=1;i=3001</Alias>
    <Alias Alias="CncChannelProgramStatus">ns=1;i=3002</Alias>
    <Alias Alias="CncChannelStatus">ns=1;i=3003</Alias>
    <Alias Alias="CncAxisStatus">ns=1;i=3004</Alias>
    <Alias Alias="CncSpindleStatus">ns=1;i=3005</Alias>
    <Alias Alias="CncOperationMode">ns=1;i=3006</Alias>
    <Alias Alias="CncPositionDataType">ns=1;i=3007</Alias>
  </Aliases>
  <Extensions>
    <Extension>
      <ua:ModelInfo Tool="UaModeler" Hash="QGsDun7DUSZpmbYY+TCJzQ==" Version="1.5.2" xmlns:ua="http://unifiedautomation.com/Configuration/NodeSet.xsd" />
    </Extension>
  </Extensions>
  <UADataType NodeId="ns=1;i=3004" BrowseName="1:CncAxisStatus">
    <DisplayName Locale="en">CncAxisStatus</DisplayName>
    <Description Locale="en">Status of a CNC axis.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.1</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6976</Reference>
    </References>
    <Definition Name="1:CncAxisStatus">
      <Field Name="InPosition" Value="0">
        <Description Locale="en">Axis reached commanded position</Description>
      </Field>
      <Field Name="Moving" Value="1">
        <Description Locale="en">Axis is moving to reach commanded position</Description>
      </Field>
      <Field Name="Parked" Value="2">
        <Description Locale="en">Axis is configured but not active</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6976" BrowseName="EnumValues" ParentNodeId="ns=1;i=3004" DataType="EnumValueType" ValueRank="1" ArrayDimensions="3">
    <DisplayName>EnumValues</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3004</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>0</uax:Value>
              <uax:DisplayName>
                <uax:Text>InPosition</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Axis reached commanded position</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>1</uax:Value>
              <uax:DisplayName>
                <uax:Text>Moving</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Axis is moving to reach commanded position</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>2</uax:Value>
              <uax:DisplayName>
                <uax:Text>Parked</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Axis is configured but not active</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3002" BrowseName="1:CncChannelProgramStatus" SymbolicName="CncChannelProgStatus">
    <DisplayName Locale="en">CncChannelProgramStatus</DisplayName>
    <Description Locale="en">Status of program execution within a channel.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.5</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6225</Reference>
    </References>
    <Definition Name="1:CncChannelProgramStatus">
      <Field Name="Stopped" Value="0">
        <Description Locale="en">Channel program stopped</Description>
      </Field>
      <Field Name="Running" Value="1">
        <Description Locale="en">Channel program running</Description>
      </Field>
      <Field Name="Waiting" Value="2">
        <Description Locale="en">Channel program in waiting state</Description>
      </Field>
      <Field Name="Interrupted" Value="3">
        <Description Locale="en">Channel program interrupted</Description>
      </Field>
      <Field Name="Canceled" Value="4">
        <Description Locale="en">Channel program canceled</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6225" BrowseName="EnumValues" ParentNodeId="ns=1;i=3002" DataType="EnumValueType" ValueRank="1" ArrayDimensions="5">
    <DisplayName>EnumValues</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>0</uax:Value>
              <uax:DisplayName>
                <uax:Text>Stopped</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel program stopped</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>1</uax:Value>
              <uax:DisplayName>
                <uax:Text>Running</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel program running</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>2</uax:Value>
              <uax:DisplayName>
                <uax:Text>Waiting</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel program in waiting state</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>3</uax:Value>
              <uax:DisplayName>
                <uax:Text>Interrupted</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel program interrupted</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>4</uax:Value>
              <uax:DisplayName>
                <uax:Text>Canceled</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel program canceled</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3003" BrowseName="1:CncChannelStatus">
    <DisplayName Locale="en">CncChannelStatus</DisplayName>
    <Description Locale="en">Status of a CNC channel.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.4</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6223</Reference>
    </References>
    <Definition Name="1:CncChannelStatus">
      <Field Name="Active" Value="0">
        <Description Locale="en">Channel active</Description>
      </Field>
      <Field Name="Interrupted" Value="1">
        <Description Locale="en">Channel interrupted</Description>
      </Field>
      <Field Name="Reset" Value="2">
        <Description Locale="en">Channel resetting</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6223" BrowseName="EnumValues" ParentNodeId="ns=1;i=3003" DataType="EnumValueType" ValueRank="1" ArrayDimensions="3">
    <DisplayName>EnumValues</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>0</uax:Value>
              <uax:DisplayName>
                <uax:Text>Active</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel active</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>1</uax:Value>
              <uax:DisplayName>
                <uax:Text>Interrupted</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel interrupted</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>2</uax:Value>
              <uax:DisplayName>
                <uax:Text>Reset</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Channel resetting</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3006" BrowseName="1:CncOperationMode">
    <DisplayName Locale="en">CncOperationMode</DisplayName>
    <Description Locale="en">Modes of operation.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.6</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7106</Reference>
    </References>
    <Definition Name="1:CncOperationMode">
      <Field Name="Manual" Value="0" />
      <Field Name="MDA" Value="1" />
      <Field Name="Automatic" Value="2" />
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=7106" BrowseName="EnumStrings" ParentNodeId="ns=1;i=3006" DataType="LocalizedText" ValueRank="1" ArrayDimensions="3">
    <DisplayName>EnumStrings</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfLocalizedText xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:LocalizedText>
          <uax:Text>Manual</uax:Text>
        </uax:LocalizedText>
        <uax:LocalizedText>
          <uax:Text>MDA</uax:Text>
        </uax:LocalizedText>
        <uax:LocalizedText>
          <uax:Text>Automatic</uax:Text>
        </uax:LocalizedText>
      </uax:ListOfLocalizedText>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3005" BrowseName="1:CncSpindleStatus">
    <DisplayName Locale="en">CncSpindleStatus</DisplayName>
    <Description Locale="en">Status of a CNC spindle.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.2</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6224</Reference>
    </References>
    <Definition Name="1:CncSpindleStatus">
      <Field Name="Stopped" Value="0">
        <Description Locale="en">Spindle stopped</Description>
      </Field>
      <Field Name="InTargetArea" Value="1">
        <Description Locale="en">Spindle reached commanded velocity</Description>
      </Field>
      <Field Name="Accelerating" Value="2">
        <Description Locale="en">Spindle accelerating</Description>
      </Field>
      <Field Name="Decelerating" Value="3">
        <Description Locale="en">Spindle decelerating</Description>
      </Field>
      <Field Name="Parked" Value="4">
        <Description Locale="en">Spindle configured but not active</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6224" BrowseName="EnumValues" ParentNodeId="ns=1;i=3005" DataType="EnumValueType" ValueRank="1" ArrayDimensions="5">
    <DisplayName>EnumValues</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3005</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>0</uax:Value>
              <uax:DisplayName>
                <uax:Text>Stopped</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Spindle stopped</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>1</uax:Value>
              <uax:DisplayName>
                <uax:Text>InTargetArea</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Spindle reached commanded velocity</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>2</uax:Value>
              <uax:DisplayName>
                <uax:Text>Accelerating</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Spindle accelerating</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>3</uax:Value>
              <uax:DisplayName>
                <uax:Text>Decelerating</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Spindle decelerating</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>4</uax:Value>
              <uax:DisplayName>
                <uax:Text>Parked</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Spindle configured but not active</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3001" BrowseName="1:CncSpindleTurnDirection">
    <DisplayName Locale="en">CncSpindleTurnDirection</DisplayName>
    <Description Locale="en">Turn direction of a CNC spindle.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.2.3</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=29</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6146</Reference>
    </References>
    <Definition Name="1:CncSpindleTurnDirection">
      <Field Name="None" Value="0">
        <Description Locale="en">No rotation</Description>
      </Field>
      <Field Name="CW" Value="1">
        <Description Locale="en">Clockwise</Description>
      </Field>
      <Field Name="CCW" Value="2">
        <Description Locale="en">Counter Clockwise</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6146" BrowseName="EnumValues" ParentNodeId="ns=1;i=3001" DataType="EnumValueType" ValueRank="1" ArrayDimensions="3">
    <DisplayName>EnumValues</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=3001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>0</uax:Value>
              <uax:DisplayName>
                <uax:Text>None</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>No rotation</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>1</uax:Value>
              <uax:DisplayName>
                <uax:Text>CW</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Clockwise</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
        <uax:ExtensionObject>
          <uax:TypeId>
            <uax:Identifier>i=7616</uax:Identifier>
          </uax:TypeId>
          <uax:Body>
            <uax:EnumValueType>
              <uax:Value>2</uax:Value>
              <uax:DisplayName>
                <uax:Text>CCW</uax:Text>
              </uax:DisplayName>
              <uax:Description>
                <uax:Locale>en</uax:Locale>
                <uax:Text>Counter Clockwise</uax:Text>
              </uax:Description>
            </uax:EnumValueType>
          </uax:Body>
        </uax:ExtensionObject>
      </uax:ListOfExtensionObject>
    </Value>
  </UAVariable>
  <UADataType NodeId="ns=1;i=3007" BrowseName="1:CncPositionDataType">
    <DisplayName Locale="en">CncPositionDataType</DisplayName>
    <Description Locale="en">Structure of position elements.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.3.2</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=22</Reference>
      <Reference ReferenceType="HasEncoding">ns=1;i=5001</Reference>
      <Reference ReferenceType="HasEncoding">ns=1;i=5007</Reference>
    </References>
    <Definition Name="1:CncPositionDataType">
      <Field Name="ActPos" DataType="Double">
        <Description>Position current value.</Description>
      </Field>
      <Field Name="CmdPos" DataType="Double">
        <Description>Position setpoint value.</Description>
      </Field>
      <Field Name="RemDist" DataType="Double">
        <Description>Remaining distance.</Description>
      </Field>
    </Definition>
  </UADataType>
  <UAVariable NodeId="ns=1;i=6042" BrowseName="1:CncPositionDataType" ParentNodeId="ns=1;i=6022" DataType="String">
    <DisplayName Locale="en">CncPositionDataType</DisplayName>
    <References>
      <Reference ReferenceType="HasDescription" IsForward="false">ns=1;i=5001</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=69</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">CncPositionDataType</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6043" BrowseName="1:CncPositionDataType" ParentNodeId="ns=1;i=6038" DataType="String">
    <DisplayName Locale="en">CncPositionDataType</DisplayName>
    <References>
      <Reference ReferenceType="HasDescription" IsForward="false">ns=1;i=5007</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6038</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=69</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">//xs:element[@name='CncPositionDataType']</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6022" BrowseName="1:CncSystems" SymbolicName="CncSystems_BinarySchema" DataType="ByteString">
    <DisplayName>CncSystems</DisplayName>
    <Description>Collects the data type descriptions of http://opcfoundation.org/UA/CNC</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6042</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">i=93</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=72</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6035</Reference>
    </References>
    <Value>
      <uax:ByteString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">PG9wYzpUeXBlRGljdGlvbmFyeSB4bWxuczp4c2k9Imh0dHA6Ly93d3cudzMub3JnLzIwMDEvWE1MU2NoZ
        W1hLWluc3RhbmNlIiB4bWxuczp0bnM9Imh0dHA6Ly9vcGNmb3VuZGF0aW9uLm9yZy9VQS9DT
        kMiIERlZmF1bHRCeXRlT3JkZXI9IkxpdHRsZUVuZGlhbiIgeG1sbnM6b3BjPSJodHRwOi8vb
        3BjZm91bmRhdGlvbi5vcmcvQmluYXJ5U2NoZW1hLyIgeG1sbnM6dWE9Imh0dHA6Ly9vcGNmb
        3VuZGF0aW9uLm9yZy9VQS8iIFRhcmdldE5hbWVzcGFjZT0iaHR0cDovL29wY2ZvdW5kYXRpb
        24ub3JnL1VBL0NOQyI+CiA8b3BjOkltcG9ydCBOYW1lc3BhY2U9Imh0dHA6Ly9vcGNmb3VuZ
        GF0aW9uLm9yZy9VQS8iLz4KIDxvcGM6U3RydWN0dXJlZFR5cGUgQmFzZVR5cGU9InVhOkV4d
        GVuc2lvbk9iamVjdCIgTmFtZT0iQ25jUG9zaXRpb25EYXRhVHlwZSI+CiAgPG9wYzpEb2N1b
        WVudGF0aW9uPlN0cnVjdHVyZSBvZiBwb3NpdGlvbiBlbGVtZW50cy48L29wYzpEb2N1bWVud
        GF0aW9uPgogIDxvcGM6RmllbGQgVHlwZU5hbWU9Im9wYzpEb3VibGUiIE5hbWU9IkFjdFBvc
        yIvPgogIDxvcGM6RmllbGQgVHlwZU5hbWU9Im9wYzpEb3VibGUiIE5hbWU9IkNtZFBvcyIvP
        gogIDxvcGM6RmllbGQgVHlwZU5hbWU9Im9wYzpEb3VibGUiIE5hbWU9IlJlbURpc3QiLz4KI
        Dwvb3BjOlN0cnVjdHVyZWRUeXBlPgogPG9wYzpFbnVtZXJhdGVkVHlwZSBMZW5ndGhJbkJpd
        HM9IjMyIiBOYW1lPSJDbmNBeGlzU3RhdHVzIj4KICA8b3BjOkRvY3VtZW50YXRpb24+U3Rhd
        HVzIG9mIGEgQ05DIGF4aXMuPC9vcGM6RG9jdW1lbnRhdGlvbj4KICA8b3BjOkVudW1lcmF0Z
        WRWYWx1ZSBOYW1lPSJJblBvc2l0aW9uIiBWYWx1ZT0iMCIvPgogIDxvcGM6RW51bWVyYXRlZ
        FZhbHVlIE5hbWU9Ik1vdmluZyIgVmFsdWU9IjEiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1Z
        SBOYW1lPSJQYXJrZWQiIFZhbHVlPSIyIi8+CiA8L29wYzpFbnVtZXJhdGVkVHlwZT4KIDxvc
        GM6RW51bWVyYXRlZFR5cGUgTGVuZ3RoSW5CaXRzPSIzMiIgTmFtZT0iQ25jQ2hhbm5lbFByb
        2dyYW1TdGF0dXMiPgogIDxvcGM6RG9jdW1lbnRhdGlvbj5TdGF0dXMgb2YgcHJvZ3JhbSBle
        GVjdXRpb24gd2l0aGluIGEgY2hhbm5lbC48L29wYzpEb2N1bWVudGF0aW9uPgogIDxvcGM6R
        W51bWVyYXRlZFZhbHVlIE5hbWU9IlN0b3BwZWQiIFZhbHVlPSIwIi8+CiAgPG9wYzpFbnVtZ
        XJhdGVkVmFsdWUgTmFtZT0iUnVubmluZyIgVmFsdWU9IjEiLz4KICA8b3BjOkVudW1lcmF0Z
        WRWYWx1ZSBOYW1lPSJXYWl0aW5nIiBWYWx1ZT0iMiIvPgogIDxvcGM6RW51bWVyYXRlZFZhb
        HVlIE5hbWU9IkludGVycnVwdGVkIiBWYWx1ZT0iMyIvPgogIDxvcGM6RW51bWVyYXRlZFZhb
        HVlIE5hbWU9IkNhbmNlbGVkIiBWYWx1ZT0iNCIvPgogPC9vcGM6RW51bWVyYXRlZFR5cGU+C
        iA8b3BjOkVudW1lcmF0ZWRUeXBlIExlbmd0aEluQml0cz0iMzIiIE5hbWU9IkNuY0NoYW5uZ
        WxTdGF0dXMiPgogIDxvcGM6RG9jdW1lbnRhdGlvbj5TdGF0dXMgb2YgYSBDTkMgY2hhbm5lb
        C48L29wYzpEb2N1bWVudGF0aW9uPgogIDxvcGM6RW51bWVyYXRlZFZhbHVlIE5hbWU9IkFjd
        Gl2ZSIgVmFsdWU9IjAiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lPSJJbnRlcnJ1c
        HRlZCIgVmFsdWU9IjEiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lPSJSZXNldCIgV
        mFsdWU9IjIiLz4KIDwvb3BjOkVudW1lcmF0ZWRUeXBlPgogPG9wYzpFbnVtZXJhdGVkVHlwZ
        SBMZW5ndGhJbkJpdHM9IjMyIiBOYW1lPSJDbmNPcGVyYXRpb25Nb2RlIj4KICA8b3BjOkRvY
        3VtZW50YXRpb24+TW9kZXMgb2Ygb3BlcmF0aW9uLjwvb3BjOkRvY3VtZW50YXRpb24+CiAgP
        G9wYzpFbnVtZXJhdGVkVmFsdWUgTmFtZT0iTWFudWFsIiBWYWx1ZT0iMCIvPgogIDxvcGM6R
        W51bWVyYXRlZFZhbHVlIE5hbWU9Ik1EQSIgVmFsdWU9IjEiLz4KICA8b3BjOkVudW1lcmF0Z
        WRWYWx1ZSBOYW1lPSJBdXRvbWF0aWMiIFZhbHVlPSIyIi8+CiA8L29wYzpFbnVtZXJhdGVkV
        HlwZT4KIDxvcGM6RW51bWVyYXRlZFR5cGUgTGVuZ3RoSW5CaXRzPSIzMiIgTmFtZT0iQ25jU
        3BpbmRsZVN0YXR1cyI+CiAgPG9wYzpEb2N1bWVudGF0aW9uPlN0YXR1cyBvZiBhIENOQyBzc
        GluZGxlLjwvb3BjOkRvY3VtZW50YXRpb24+CiAgPG9wYzpFbnVtZXJhdGVkVmFsdWUgTmFtZ
        T0iU3RvcHBlZCIgVmFsdWU9IjAiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lPSJJb
        lRhcmdldEFyZWEiIFZhbHVlPSIxIi8+CiAgPG9wYzpFbnVtZXJhdGVkVmFsdWUgTmFtZT0iQ
        WNjZWxlcmF0aW5nIiBWYWx1ZT0iMiIvPgogIDxvcGM6RW51bWVyYXRlZFZhbHVlIE5hbWU9I
        kRlY2VsZXJhdGluZyIgVmFsdWU9IjMiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lP
        SJQYXJrZWQiIFZhbHVlPSI0Ii8+CiA8L29wYzpFbnVtZXJhdGVkVHlwZT4KIDxvcGM6RW51b
        WVyYXRlZFR5cGUgTGVuZ3RoSW5CaXRzPSIzMiIgTmFtZT0iQ25jU3BpbmRsZVR1cm5EaXJlY
        3Rpb24iPgogIDxvcGM6RG9jdW1lbnRhdGlvbj5UdXJuIGRpcmVjdGlvbiBvZiBhIENOQyBzc
        GluZGxlLjwvb3BjOkRvY3VtZW50YXRpb24+CiAgPG9wYzpFbnVtZXJhdGVkVmFsdWUgTmFtZ
        T0iTm9uZSIgVmFsdWU9IjAiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lPSJDVyIgV
        mFsdWU9IjEiLz4KICA8b3BjOkVudW1lcmF0ZWRWYWx1ZSBOYW1lPSJDQ1ciIFZhbHVlPSIyI
        i8+CiA8L29wYzpFbnVtZXJhdGVkVHlwZT4KPC9vcGM6VHlwZURpY3Rpb25hcnk+Cg==</uax:ByteString>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6035" BrowseName="NamespaceUri" ParentNodeId="ns=1;i=6022" DataType="String">
    <DisplayName>NamespaceUri</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">http://opcfoundation.org/UA/CNC</uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6038" BrowseName="1:CncSystems" SymbolicName="CncSystems_XmlSchema" DataType="ByteString">
    <DisplayName>CncSystems</DisplayName>
    <Description>Collects the data type descriptions of http://opcfoundation.org/UA/CNC</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6043</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">i=92</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=72</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6040</Reference>
    </References>
    <Value>
      <uax:ByteString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">PHhzOnNjaGVtYSBlbGVtZW50Rm9ybURlZmF1bHQ9InF1YWxpZmllZCIgdGFyZ2V0TmFtZXNwYWNlPSJod
        HRwOi8vb3BjZm91bmRhdGlvbi5vcmcvVUEvQ05DL1R5cGVzLnhzZCIgeG1sbnM6dG5zPSJod
        HRwOi8vb3BjZm91bmRhdGlvbi5vcmcvVUEvQ05DL1R5cGVzLnhzZCIgeG1sbnM6dWE9Imh0d
        HA6Ly9vcGNmb3VuZGF0aW9uLm9yZy9VQS8yMDA4LzAyL1R5cGVzLnhzZCIgeG1sbnM6eHM9I
        mh0dHA6Ly93d3cudzMub3JnLzIwMDEvWE1MU2NoZW1hIj4KIDx4czppbXBvcnQgbmFtZXNwY
        WNlPSJodHRwOi8vb3BjZm91bmRhdGlvbi5vcmcvVUEvMjAwOC8wMi9UeXBlcy54c2QiLz4KI
        Dx4czpzaW1wbGVUeXBlIG5hbWU9IkNuY0F4aXNTdGF0dXMiPgogIDx4czphbm5vdGF0aW9uP
        gogICA8eHM6ZG9jdW1lbnRhdGlvbj5TdGF0dXMgb2YgYSBDTkMgYXhpcy48L3hzOmRvY3VtZ
        W50YXRpb24+CiAgPC94czphbm5vdGF0aW9uPgogIDx4czpyZXN0cmljdGlvbiBiYXNlPSJ4c
        zpzdHJpbmciPgogICA8eHM6ZW51bWVyYXRpb24gdmFsdWU9IkluUG9zaXRpb25fMCIvPgogI
        CA8eHM6ZW51bWVyYXRpb24gdmFsdWU9Ik1vdmluZ18xIi8+CiAgIDx4czplbnVtZXJhdGlvb
        iB2YWx1ZT0iUGFya2VkXzIiLz4KICA8L3hzOnJlc3RyaWN0aW9uPgogPC94czpzaW1wbGVUe
        XBlPgogPHhzOmVsZW1lbnQgdHlwZT0idG5zOkNuY0F4aXNTdGF0dXMiIG5hbWU9IkNuY0F4a
        XNTdGF0dXMiLz4KIDx4czpjb21wbGV4VHlwZSBuYW1lPSJMaXN0T2ZDbmNBeGlzU3RhdHVzI
        j4KICA8eHM6c2VxdWVuY2U+CiAgIDx4czplbGVtZW50IG1pbk9jY3Vycz0iMCIgbWF4T2Njd
        XJzPSJ1bmJvdW5kZWQiIHR5cGU9InRuczpDbmNBeGlzU3RhdHVzIiBuYW1lPSJDbmNBeGlzU
        3RhdHVzIiBuaWxsYWJsZT0idHJ1ZSIvPgogIDwveHM6c2VxdWVuY2U+CiA8L3hzOmNvbXBsZ
        XhUeXBlPgogPHhzOmVsZW1lbnQgdHlwZT0idG5zOkxpc3RPZkNuY0F4aXNTdGF0dXMiIG5hb
        WU9Ikxpc3RPZkNuY0F4aXNTdGF0dXMiIG5pbGxhYmxlPSJ0cnVlIi8+CiA8eHM6c2ltcGxlV
        HlwZSBuYW1lPSJDbmNDaGFubmVsUHJvZ3JhbVN0YXR1cyI+CiAgPHhzOmFubm90YXRpb24+C
        iAgIDx4czpkb2N1bWVudGF0aW9uPlN0YXR1cyBvZiBwcm9ncmFtIGV4ZWN1dGlvbiB3aXRoa
        W4gYSBjaGFubmVsLjwveHM6ZG9jdW1lbnRhdGlvbj4KICA8L3hzOmFubm90YXRpb24+CiAgP
        HhzOnJlc3RyaWN0aW9uIGJhc2U9InhzOnN0cmluZyI+CiAgIDx4czplbnVtZXJhdGlvbiB2Y
        Wx1ZT0iU3RvcHBlZF8wIi8+CiAgIDx4czplbnVtZXJhdGlvbiB2YWx1ZT0iUnVubmluZ18xI
        i8+CiAgIDx4czplbnVtZXJhdGlvbiB2YWx1ZT0iV2FpdGluZ18yIi8+CiAgIDx4czplbnVtZ
        XJhdGlvbiB2YWx1ZT0iSW50ZXJydXB0ZWRfMyIvPgogICA8eHM6ZW51bWVyYXRpb24gdmFsd
        WU9IkNhbmNlbGVkXzQiLz4KICA8L3hzOnJlc3RyaWN0aW9uPgogPC94czpzaW1wbGVUeXBlP
        gogPHhzOmVsZW1lbnQgdHlwZT0idG5zOkNuY0NoYW5uZWxQcm9ncmFtU3RhdHVzIiBuYW1lP
        SJDbmNDaGFubmVsUHJvZ3JhbVN0YXR1cyIvPgogPHhzOmNvbXBsZXhUeXBlIG5hbWU9Ikxpc
        3RPZkNuY0NoYW5uZWxQcm9ncmFtU3RhdHVzIj4KICA8eHM6c2VxdWVuY2U+CiAgIDx4czplb
        GVtZW50IG1pbk9jY3Vycz0iMCIgbWF4T2NjdXJzPSJ1bmJvdW5kZWQiIHR5cGU9InRuczpDb
        mNDaGFubmVsUHJvZ3JhbVN0YXR1cyIgbmFtZT0iQ25jQ2hhbm5lbFByb2dyYW1TdGF0dXMiI
        G5pbGxhYmxlPSJ0cnVlIi8+CiAgPC94czpzZXF1ZW5jZT4KIDwveHM6Y29tcGxleFR5cGU+C
        iA8eHM6ZWxlbWVudCB0eXBlPSJ0bnM6TGlzdE9mQ25jQ2hhbm5lbFByb2dyYW1TdGF0dXMiI
        G5hbWU9Ikxpc3RPZkNuY0NoYW5uZWxQcm9ncmFtU3RhdHVzIiBuaWxsYWJsZT0idHJ1ZSIvP
        gogPHhzOnNpbXBsZVR5cGUgbmFtZT0iQ25jQ2hhbm5lbFN0YXR1cyI+CiAgPHhzOmFubm90Y
        XRpb24+CiAgIDx4czpkb2N1bWVudGF0aW9uPlN0YXR1cyBvZiBhIENOQyBjaGFubmVsLjwve
        HM6ZG9jdW1lbnRhdGlvbj4KICA8L3hzOmFubm90YXRpb24+CiAgPHhzOnJlc3RyaWN0aW9uI
        GJhc2U9InhzOnN0cmluZyI+CiAgIDx4czplbnVtZXJhdGlvbiB2YWx1ZT0iQWN0aXZlXzAiL
        z4KICAgPHhzOmVudW1lcmF0aW9uIHZhbHVlPSJJbnRlcnJ1cHRlZF8xIi8+CiAgIDx4czplb
        nVtZXJhdGlvbiB2YWx1ZT0iUmVzZXRfMiIvPgogIDwveHM6cmVzdHJpY3Rpb24+CiA8L3hzO
        nNpbXBsZVR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlPSJ0bnM6Q25jQ2hhbm5lbFN0YXR1cyIgb
        mFtZT0iQ25jQ2hhbm5lbFN0YXR1cyIvPgogPHhzOmNvbXBsZXhUeXBlIG5hbWU9Ikxpc3RPZ
        kNuY0NoYW5uZWxTdGF0dXMiPgogIDx4czpzZXF1ZW5jZT4KICAgPHhzOmVsZW1lbnQgbWluT
        2NjdXJzPSIwIiBtYXhPY2N1cnM9InVuYm91bmRlZCIgdHlwZT0idG5zOkNuY0NoYW5uZWxTd
        GF0dXMiIG5hbWU9IkNuY0NoYW5uZWxTdGF0dXMiIG5pbGxhYmxlPSJ0cnVlIi8+CiAgPC94c
        zpzZXF1ZW5jZT4KIDwveHM6Y29tcGxleFR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlPSJ0bnM6T
        GlzdE9mQ25jQ2hhbm5lbFN0YXR1cyIgbmFtZT0iTGlzdE9mQ25jQ2hhbm5lbFN0YXR1cyIgb
        mlsbGFibGU9InRydWUiLz4KIDx4czpzaW1wbGVUeXBlIG5hbWU9IkNuY09wZXJhdGlvbk1vZ
        GUiPgogIDx4czphbm5vdGF0aW9uPgogICA8eHM6ZG9jdW1lbnRhdGlvbj5Nb2RlcyBvZiBvc
        GVyYXRpb24uPC94czpkb2N1bWVudGF0aW9uPgogIDwveHM6YW5ub3RhdGlvbj4KICA8eHM6c
        mVzdHJpY3Rpb24gYmFzZT0ieHM6c3RyaW5nIj4KICAgPHhzOmVudW1lcmF0aW9uIHZhbHVlP
        SJNYW51YWxfMCIvPgogICA8eHM6ZW51bWVyYXRpb24gdmFsdWU9Ik1EQV8xIi8+CiAgIDx4c
        zplbnVtZXJhdGlvbiB2YWx1ZT0iQXV0b21hdGljXzIiLz4KICA8L3hzOnJlc3RyaWN0aW9uP
        gogPC94czpzaW1wbGVUeXBlPgogPHhzOmVsZW1lbnQgdHlwZT0idG5zOkNuY09wZXJhdGlvb
        k1vZGUiIG5hbWU9IkNuY09wZXJhdGlvbk1vZGUiLz4KIDx4czpjb21wbGV4VHlwZSBuYW1lP
        SJMaXN0T2ZDbmNPcGVyYXRpb25Nb2RlIj4KICA8eHM6c2VxdWVuY2U+CiAgIDx4czplbGVtZ
        W50IG1pbk9jY3Vycz0iMCIgbWF4T2NjdXJzPSJ1bmJvdW5kZWQiIHR5cGU9InRuczpDbmNPc
        GVyYXRpb25Nb2RlIiBuYW1lPSJDbmNPcGVyYXRpb25Nb2RlIiBuaWxsYWJsZT0idHJ1ZSIvP
        gogIDwveHM6c2VxdWVuY2U+CiA8L3hzOmNvbXBsZXhUeXBlPgogPHhzOmVsZW1lbnQgdHlwZ
        T0idG5zOkxpc3RPZkNuY09wZXJhdGlvbk1vZGUiIG5hbWU9Ikxpc3RPZkNuY09wZXJhdGlvb
        k1vZGUiIG5pbGxhYmxlPSJ0cnVlIi8+CiA8eHM6c2ltcGxlVHlwZSBuYW1lPSJDbmNTcGluZ
        GxlU3RhdHVzIj4KICA8eHM6YW5ub3RhdGlvbj4KICAgPHhzOmRvY3VtZW50YXRpb24+U3Rhd
        HVzIG9mIGEgQ05DIHNwaW5kbGUuPC94czpkb2N1bWVudGF0aW9uPgogIDwveHM6YW5ub3Rhd
        Glvbj4KICA8eHM6cmVzdHJpY3Rpb24gYmFzZT0ieHM6c3RyaW5nIj4KICAgPHhzOmVudW1lc
        mF0aW9uIHZhbHVlPSJTdG9wcGVkXzAiLz4KICAgPHhzOmVudW1lcmF0aW9uIHZhbHVlPSJJb
        lRhcmdldEFyZWFfMSIvPgogICA8eHM6ZW51bWVyYXRpb24gdmFsdWU9IkFjY2VsZXJhdGluZ
        18yIi8+CiAgIDx4czplbnVtZXJhdGlvbiB2YWx1ZT0iRGVjZWxlcmF0aW5nXzMiLz4KICAgP
        HhzOmVudW1lcmF0aW9uIHZhbHVlPSJQYXJrZWRfNCIvPgogIDwveHM6cmVzdHJpY3Rpb24+C
        iA8L3hzOnNpbXBsZVR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlPSJ0bnM6Q25jU3BpbmRsZVN0Y
        XR1cyIgbmFtZT0iQ25jU3BpbmRsZVN0YXR1cyIvPgogPHhzOmNvbXBsZXhUeXBlIG5hbWU9I
        kxpc3RPZkNuY1NwaW5kbGVTdGF0dXMiPgogIDx4czpzZXF1ZW5jZT4KICAgPHhzOmVsZW1lb
        nQgbWluT2NjdXJzPSIwIiBtYXhPY2N1cnM9InVuYm91bmRlZCIgdHlwZT0idG5zOkNuY1Nwa
        W5kbGVTdGF0dXMiIG5hbWU9IkNuY1NwaW5kbGVTdGF0dXMiIG5pbGxhYmxlPSJ0cnVlIi8+C
        iAgPC94czpzZXF1ZW5jZT4KIDwveHM6Y29tcGxleFR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlP
        SJ0bnM6TGlzdE9mQ25jU3BpbmRsZVN0YXR1cyIgbmFtZT0iTGlzdE9mQ25jU3BpbmRsZVN0Y
        XR1cyIgbmlsbGFibGU9InRydWUiLz4KIDx4czpzaW1wbGVUeXBlIG5hbWU9IkNuY1NwaW5kb
        GVUdXJuRGlyZWN0aW9uIj4KICA8eHM6YW5ub3RhdGlvbj4KICAgPHhzOmRvY3VtZW50YXRpb
        24+VHVybiBkaXJlY3Rpb24gb2YgYSBDTkMgc3BpbmRsZS48L3hzOmRvY3VtZW50YXRpb24+C
        iAgPC94czphbm5vdGF0aW9uPgogIDx4czpyZXN0cmljdGlvbiBiYXNlPSJ4czpzdHJpbmciP
        gogICA8eHM6ZW51bWVyYXRpb24gdmFsdWU9Ik5vbmVfMCIvPgogICA8eHM6ZW51bWVyYXRpb
        24gdmFsdWU9IkNXXzEiLz4KICAgPHhzOmVudW1lcmF0aW9uIHZhbHVlPSJDQ1dfMiIvPgogI
        DwveHM6cmVzdHJpY3Rpb24+CiA8L3hzOnNpbXBsZVR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlP
        SJ0bnM6Q25jU3BpbmRsZVR1cm5EaXJlY3Rpb24iIG5hbWU9IkNuY1NwaW5kbGVUdXJuRGlyZ
        WN0aW9uIi8+CiA8eHM6Y29tcGxleFR5cGUgbmFtZT0iTGlzdE9mQ25jU3BpbmRsZVR1cm5Ea
        XJlY3Rpb24iPgogIDx4czpzZXF1ZW5jZT4KICAgPHhzOmVsZW1lbnQgbWluT2NjdXJzPSIwI
        iBtYXhPY2N1cnM9InVuYm91bmRlZCIgdHlwZT0idG5zOkNuY1NwaW5kbGVUdXJuRGlyZWN0a
        W9uIiBuYW1lPSJDbmNTcGluZGxlVHVybkRpcmVjdGlvbiIgbmlsbGFibGU9InRydWUiLz4KI
        CA8L3hzOnNlcXVlbmNlPgogPC94czpjb21wbGV4VHlwZT4KIDx4czplbGVtZW50IHR5cGU9I
        nRuczpMaXN0T2ZDbmNTcGluZGxlVHVybkRpcmVjdGlvbiIgbmFtZT0iTGlzdE9mQ25jU3Bpb
        mRsZVR1cm5EaXJlY3Rpb24iIG5pbGxhYmxlPSJ0cnVlIi8+CiA8eHM6Y29tcGxleFR5cGUgb
        mFtZT0iQ25jUG9zaXRpb25EYXRhVHlwZSI+CiAgPHhzOmFubm90YXRpb24+CiAgIDx4czpkb
        2N1bWVudGF0aW9uPlN0cnVjdHVyZSBvZiBwb3NpdGlvbiBlbGVtZW50cy48L3hzOmRvY3VtZ
        W50YXRpb24+CiAgPC94czphbm5vdGF0aW9uPgogIDx4czpzZXF1ZW5jZT4KICAgPHhzOmVsZ
        W1lbnQgbWluT2NjdXJzPSIwIiBtYXhPY2N1cnM9IjEiIHR5cGU9InhzOmRvdWJsZSIgbmFtZ
        T0iQWN0UG9zIi8+CiAgIDx4czplbGVtZW50IG1pbk9jY3Vycz0iMCIgbWF4T2NjdXJzPSIxI
        iB0eXBlPSJ4czpkb3VibGUiIG5hbWU9IkNtZFBvcyIvPgogICA8eHM6ZWxlbWVudCBtaW5PY
        2N1cnM9IjAiIG1heE9jY3Vycz0iMSIgdHlwZT0ieHM6ZG91YmxlIiBuYW1lPSJSZW1EaXN0I
        i8+CiAgPC94czpzZXF1ZW5jZT4KIDwveHM6Y29tcGxleFR5cGU+CiA8eHM6ZWxlbWVudCB0e
        XBlPSJ0bnM6Q25jUG9zaXRpb25EYXRhVHlwZSIgbmFtZT0iQ25jUG9zaXRpb25EYXRhVHlwZ
        SIvPgogPHhzOmNvbXBsZXhUeXBlIG5hbWU9Ikxpc3RPZkNuY1Bvc2l0aW9uRGF0YVR5cGUiP
        gogIDx4czpzZXF1ZW5jZT4KICAgPHhzOmVsZW1lbnQgbWluT2NjdXJzPSIwIiBtYXhPY2N1c
        nM9InVuYm91bmRlZCIgdHlwZT0idG5zOkNuY1Bvc2l0aW9uRGF0YVR5cGUiIG5hbWU9IkNuY
        1Bvc2l0aW9uRGF0YVR5cGUiIG5pbGxhYmxlPSJ0cnVlIi8+CiAgPC94czpzZXF1ZW5jZT4KI
        DwveHM6Y29tcGxleFR5cGU+CiA8eHM6ZWxlbWVudCB0eXBlPSJ0bnM6TGlzdE9mQ25jUG9za
        XRpb25EYXRhVHlwZSIgbmFtZT0iTGlzdE9mQ25jUG9zaXRpb25EYXRhVHlwZSIgbmlsbGFib
        GU9InRydWUiLz4KPC94czpzY2hlbWE+Cg==</uax:ByteString>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6040" BrowseName="NamespaceUri" ParentNodeId="ns=1;i=6038" DataType="String">
    <DisplayName>NamespaceUri</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6038</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">http://opcfoundation.org/UA/CNC/Types.xsd</uax:String>
    </Value>
  </UAVariable>
  <UAVariableType NodeId="ns=1;i=2001" BrowseName="1:CncPositionVariableType" DataType="CncPositionDataType">
    <DisplayName Locale="en">CncPositionVariableType</DisplayName>
    <Description Locale="en">Group of position values.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/7.3.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6046</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6044</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=63</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6829</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6881</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6050</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariableType>
  <UAVariable NodeId="ns=1;i=6046" BrowseName="1:ActPos" ParentNodeId="ns=1;i=2001" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6044" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=2001" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6829" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=2001" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6881" BrowseName="1:EURange" ParentNodeId="ns=1;i=2001" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6050" BrowseName="1:RemDist" ParentNodeId="ns=1;i=2001" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=2001</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1011" BrowseName="1:CncMessageType">
    <DisplayName Locale="en">CncMessageType</DisplayName>
    <Description Locale="en">Event transmitting simple information messages.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.11.2</Documentation>
    <References>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=2041</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=5008</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=5024</Reference>
    </References>
  </UAObjectType>
  <UAObjectType NodeId="ns=1;i=1006" BrowseName="1:CncAlarmType">
    <DisplayName Locale="en">CncAlarmType</DisplayName>
    <Description Locale="en">Event transmitting Alarms within a CNC system.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.10.2</Documentation>
    <References>
      <Reference ReferenceType="HasProperty">ns=1;i=6865</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6862</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=10523</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6854</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="GeneratesEvent" IsForward="false">ns=1;i=5008</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;i=6865" BrowseName="1:AlarmIdentifier" ParentNodeId="ns=1;i=1006" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AlarmIdentifier</DisplayName>
    <Description Locale="en">Unique alarm number.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6862" BrowseName="1:AuxParameters" ParentNodeId="ns=1;i=1006" DataType="String" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AuxParameters</DisplayName>
    <Description Locale="en">Array of auxiliary parameter for additional alarm description.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1006</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6854" BrowseName="1:HelpSource" ParentNodeId="ns=1;i=1006" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">HelpSource</DisplayName>
    <Description Locale="en">Additional information to message giving information on how to solve problem that caused the alarm.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1006</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1008" BrowseName="1:CncAxisListType">
    <DisplayName Locale="en">CncAxisListType</DisplayName>
    <Description Locale="en">List of CNC axis objects.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.2.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=58</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
    </References>
  </UAObjectType>
  <UAObject NodeId="ns=1;i=5019" BrowseName="1:&lt;CncAxis&gt;" SymbolicName="S_CncAxis_" ParentNodeId="ns=1;i=1008">
    <DisplayName Locale="en">&lt;CncAxis&gt;</DisplayName>
    <Description Locale="en">CNC axis object.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1008</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6654</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6655</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6658</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6636</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6661</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6665</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6668</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6649</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6650</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6669</Reference>
      <Reference ReferenceType="HasModellingRule">i=11508</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6938</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6956</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6651</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6654" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5019" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6655" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5019" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6656</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6657</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6656" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6655" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6655</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6657" BrowseName="EURange" ParentNodeId="ns=1;i=6655" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6655</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6658" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5019" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6659</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6660</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6659" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6658" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6658</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6660" BrowseName="EURange" ParentNodeId="ns=1;i=6658" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6658</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6636" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5019" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6661" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5019" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6662</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6664</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6662" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6661" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6661</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6664" BrowseName="EURange" ParentNodeId="ns=1;i=6661" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6661</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6665" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5019" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6666</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6667</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6666" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6665" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6665</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6667" BrowseName="EURange" ParentNodeId="ns=1;i=6665" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6665</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6668" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5019" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6649" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5019" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6650" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5019" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6669" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5019" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6938" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5019" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6939</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6940</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6941</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6942</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6955</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6939" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6938" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6938</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6940" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6938" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6938</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6941" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6938" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6938</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6942" BrowseName="1:EURange" ParentNodeId="ns=1;i=6938" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6938</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6955" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6938" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6938</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6956" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5019" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6958</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6959</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6960</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6961</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6962</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6958" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6956" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6956</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6959" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6956" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6956</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6960" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6956" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6956</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6961" BrowseName="1:EURange" ParentNodeId="ns=1;i=6956" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6956</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6962" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6956" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6956</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6651" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5019" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6652</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6653</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5019</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6652" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6651" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6651</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6653" BrowseName="EURange" ParentNodeId="ns=1;i=6651" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6651</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1010" BrowseName="1:CncChannelListType">
    <DisplayName Locale="en">CncChannelListType</DisplayName>
    <Description Locale="en">List of CNC channel objects.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.4.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=58</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
    </References>
  </UAObjectType>
  <UAObject NodeId="ns=1;i=5003" BrowseName="1:&lt;CncChannel&gt;" SymbolicName="S_CncChannel_" ParentNodeId="ns=1;i=1010">
    <DisplayName Locale="en">&lt;CncChannel&gt;</DisplayName>
    <Description Locale="en">CNC channel object.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1010</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6119</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6138</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6139</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6683</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6695</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6689</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6148</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6149</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6150</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6782</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6151</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6281</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6283</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6137</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6282</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6133</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6365</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6366</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6367</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6444</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6816</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6596</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1002</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6623</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6626</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6017</Reference>
      <Reference ReferenceType="HasModellingRule">i=11508</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6058</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6273</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6323</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6356</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6405</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6416</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6455</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6491</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6544</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6619</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6640</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6673</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6629</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6119" BrowseName="1:ActFeedrate" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActFeedrate</DisplayName>
    <Description Locale="en">Feedrate actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6129</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6131</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6129" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6119" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6119</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6131" BrowseName="EURange" ParentNodeId="ns=1;i=6119" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6119</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6138" BrowseName="1:ActGFunctions" ParentNodeId="ns=1;i=5003" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGFunctions</DisplayName>
    <Description Locale="en">Array of active G functions; there can be several G functions active at a time (modal and non-modal G functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6139" BrowseName="1:ActJogIncrement" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActJogIncrement</DisplayName>
    <Description Locale="en">Active JOG increment.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6142</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6145</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6142" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6139" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6139</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6145" BrowseName="EURange" ParentNodeId="ns=1;i=6139" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6139</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6683" BrowseName="1:ActMainProgramFile" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6695" BrowseName="1:ActMainProgramFileOffset" ParentNodeId="ns=1;i=5003" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC main program file.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6689" BrowseName="1:ActMainProgramLine" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6148" BrowseName="1:ActMainProgramName" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramName</DisplayName>
    <Description Locale="en">Name of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6149" BrowseName="1:ActMFunctions" ParentNodeId="ns=1;i=5003" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMFunctions</DisplayName>
    <Description Locale="en">Array of active M functions: there can be several M functions active at a time (modal and non-modal M functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6150" BrowseName="1:ActModalOffsetFunction" ParentNodeId="ns=1;i=5003" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActModalOffsetFunction</DisplayName>
    <Description Locale="en">Active zero offset function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6782" BrowseName="1:ActOperationMode" ParentNodeId="ns=1;i=5003" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOperationMode</DisplayName>
    <Description Locale="en">Channel's active mode of operation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6151" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Axis override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6152</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6153</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6152" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6151" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6151</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6153" BrowseName="EURange" ParentNodeId="ns=1;i=6151" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6151</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6281" BrowseName="1:ActProgramBlock" ParentNodeId="ns=1;i=5003" DataType="String" ValueRank="1" ArrayDimensions="3" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramBlock</DisplayName>
    <Description Locale="en">Block of lines containing the previous, actual and subsequent lines of a CNC part program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6283" BrowseName="1:ActProgramFile" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6137" BrowseName="1:ActProgramFileOffset" ParentNodeId="ns=1;i=5003" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6282" BrowseName="1:ActProgramLine" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6133" BrowseName="1:ActProgramName" ParentNodeId="ns=1;i=5003" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramName</DisplayName>
    <Description Locale="en">Name of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6365" BrowseName="1:ActProgramStatus" ParentNodeId="ns=1;i=5003" DataType="CncChannelProgramStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramStatus</DisplayName>
    <Description Locale="en">Active channel program status</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">1</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6366" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5003" DataType="CncChannelStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Active status of channel.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">2</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6367" BrowseName="1:BlockMode" ParentNodeId="ns=1;i=5003" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">BlockMode</DisplayName>
    <Description Locale="en">Block mode status (true in case of block mode is active, else false).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6444" BrowseName="1:CmdFeedrate" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdFeedrate</DisplayName>
    <Description Locale="en">Feedrate setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6445</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6453</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6445" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6444" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6444</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6453" BrowseName="EURange" ParentNodeId="ns=1;i=6444" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6444</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6816" BrowseName="1:CmdOperationMode" ParentNodeId="ns=1;i=5003" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOperationMode</DisplayName>
    <Description Locale="en">Channel’s mode of operation setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6596" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6597</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6622</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6597" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6596" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6596</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6622" BrowseName="EURange" ParentNodeId="ns=1;i=6596" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6596</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6623" BrowseName="1:DryRunFeed" ParentNodeId="ns=1;i=5003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">DryRunFeed</DisplayName>
    <Description Locale="en">Test feedrate.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6624</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6625</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6624" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6623" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6623</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6625" BrowseName="EURange" ParentNodeId="ns=1;i=6623" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6623</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6626" BrowseName="1:FeedHold" ParentNodeId="ns=1;i=5003" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">FeedHold</DisplayName>
    <Description Locale="en">Feed status (true in case of feed hold active, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6017" BrowseName="1:Id" ParentNodeId="ns=1;i=5003" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Id</DisplayName>
    <Description Locale="en">Unique numeric channel identifier.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6058" BrowseName="1:PosTcpBcsA" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6068</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6069</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6831</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6883</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6070</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6068" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6058" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6058</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6069" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6058" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6058</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6831" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6058" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6058</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6883" BrowseName="1:EURange" ParentNodeId="ns=1;i=6058" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6058</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6070" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6058" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6058</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6273" BrowseName="1:PosTcpBcsB" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6313</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6314</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6843</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6895</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6315</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6313" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6273" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6273</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6314" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6273" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6273</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6843" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6273" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6273</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6895" BrowseName="1:EURange" ParentNodeId="ns=1;i=6273" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6273</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6315" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6273" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6273</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6323" BrowseName="1:PosTcpBcsC" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6324</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6325</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6844</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6896</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6355</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6324" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6323" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6323</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6325" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6323" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6323</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6844" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6323" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6323</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6896" BrowseName="1:EURange" ParentNodeId="ns=1;i=6323" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6323</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6355" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6323" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6323</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6356" BrowseName="1:PosTcpBcsX" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6357</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6397</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6845</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6897</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6398</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6357" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6356" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6356</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6397" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6356" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6356</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6845" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6356" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6356</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6897" BrowseName="1:EURange" ParentNodeId="ns=1;i=6356" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6356</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6398" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6356" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6356</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6405" BrowseName="1:PosTcpBcsY" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6406</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6407</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6846</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6898</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6415</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6406" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6405" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6405</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6407" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6405" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6405</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6846" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6405" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6405</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6898" BrowseName="1:EURange" ParentNodeId="ns=1;i=6405" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6405</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6415" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6405" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6405</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6416" BrowseName="1:PosTcpBcsZ" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6417</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6443</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6847</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6899</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6454</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6417" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6416" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6416</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6443" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6416" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6416</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6847" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6416" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6416</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6899" BrowseName="1:EURange" ParentNodeId="ns=1;i=6416" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6416</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6454" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6416" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6416</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6455" BrowseName="1:PosTcpWcsA" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6481</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6482</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6848</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6900</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6483</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6481" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6455" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6455</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6482" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6455" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6455</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6848" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6455" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6455</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6900" BrowseName="1:EURange" ParentNodeId="ns=1;i=6455" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6455</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6483" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6455" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6455</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6491" BrowseName="1:PosTcpWcsB" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6492</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6493</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6849</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6901</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6516</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6492" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6491" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6491</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6493" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6491" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6491</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6849" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6491" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6491</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6901" BrowseName="1:EURange" ParentNodeId="ns=1;i=6491" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6491</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6516" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6491" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6491</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6544" BrowseName="1:PosTcpWcsC" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6577</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6587</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6850</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6902</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6595</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6577" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6544" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6544</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6587" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6544" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6544</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6850" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6544" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6544</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6902" BrowseName="1:EURange" ParentNodeId="ns=1;i=6544" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6544</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6595" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6544" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6544</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6619" BrowseName="1:PosTcpWcsX" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6628</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6638</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6851</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6903</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6639</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6628" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6619" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6619</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6638" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6619" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6619</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6851" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6619" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6619</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6903" BrowseName="1:EURange" ParentNodeId="ns=1;i=6619" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6619</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6639" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6619" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6619</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6640" BrowseName="1:PosTcpWcsY" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6670</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6671</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6852</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6904</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6672</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6670" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6640" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6640</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6671" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6640" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6640</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6852" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6640" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6640</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6904" BrowseName="1:EURange" ParentNodeId="ns=1;i=6640" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6640</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6672" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6640" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6640</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6673" BrowseName="1:PosTcpWcsZ" ParentNodeId="ns=1;i=5003" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6674</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6675</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6853</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6905</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6676</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6674" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6673" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6673</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6675" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6673" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6673</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6853" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6673" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6673</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6905" BrowseName="1:EURange" ParentNodeId="ns=1;i=6673" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6673</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6676" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6673" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6673</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6629" BrowseName="1:ToolId" ParentNodeId="ns=1;i=5003" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ToolId</DisplayName>
    <Description Locale="en">ID of active tool; returns zero if no tool is present.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5003</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1001" BrowseName="1:CncComponentType" IsAbstract="true">
    <DisplayName Locale="en">CncComponentType</DisplayName>
    <Description Locale="en">Base component for soft- or hardware elements of a CNC system.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.5.2</Documentation>
    <References>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=58</Reference>
    </References>
  </UAObjectType>
  <UAObjectType NodeId="ns=1;i=1002" BrowseName="1:CncChannelType">
    <DisplayName Locale="en">CncChannelType</DisplayName>
    <Description Locale="en">CNC channel component.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.6.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6005</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6028</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6026</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6682</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6694</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6688</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6031</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6177</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6029</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6055</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6001</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6033</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6034</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6032</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6047</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6030</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6048</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6049</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6007</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6543</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6003</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">ns=1;i=1001</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6009</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6016</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6037</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6159</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6166</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6168</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6172</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6183</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6175</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6176</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6201</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6140</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6173</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6174</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6056</Reference>
    </References>
  </UAObjectType>
  <UAObject NodeId="ns=1;i=5029" BrowseName="1:&lt;CncAxis&gt;" SymbolicName="S_CncAxis_" ParentNodeId="ns=1;i=1002">
    <DisplayName Locale="en">&lt;CncAxis&gt;</DisplayName>
    <Description Locale="en">Optional place holder for CNC axis objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7147</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7148</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7151</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7132</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7154</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7157</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7160</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7142</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7143</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7161</Reference>
      <Reference ReferenceType="HasModellingRule">i=11508</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7000</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7006</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7144</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=7147" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5029" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7148" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5029" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7149</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7150</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7149" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7148" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7148</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7150" BrowseName="EURange" ParentNodeId="ns=1;i=7148" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7148</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7151" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5029" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7152</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7153</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7152" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7151" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7151</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7153" BrowseName="EURange" ParentNodeId="ns=1;i=7151" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7151</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7132" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5029" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7154" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5029" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7155</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7156</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7155" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7154" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7154</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7156" BrowseName="EURange" ParentNodeId="ns=1;i=7154" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7154</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7157" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5029" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7158</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7159</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7158" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7157" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7157</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7159" BrowseName="EURange" ParentNodeId="ns=1;i=7157" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7157</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7160" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5029" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7142" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5029" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7143" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5029" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7161" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5029" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7000" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5029" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7001</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7002</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7003</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7004</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7005</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7001" BrowseName="1:ActPos" ParentNodeId="ns=1;i=7000" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7000</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7002" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=7000" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7000</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7003" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=7000" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7000</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7004" BrowseName="1:EURange" ParentNodeId="ns=1;i=7000" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7000</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7005" BrowseName="1:RemDist" ParentNodeId="ns=1;i=7000" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7000</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7006" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5029" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7007</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7008</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7009</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7010</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7011</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7007" BrowseName="1:ActPos" ParentNodeId="ns=1;i=7006" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7006</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7008" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=7006" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7009" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=7006" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7010" BrowseName="1:EURange" ParentNodeId="ns=1;i=7006" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7011" BrowseName="1:RemDist" ParentNodeId="ns=1;i=7006" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7006</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7144" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5029" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7145</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7146</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5029</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7145" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7144" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7144</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7146" BrowseName="EURange" ParentNodeId="ns=1;i=7144" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7144</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAObject NodeId="ns=1;i=5030" BrowseName="1:&lt;CncSpindle&gt;" SymbolicName="S_CncSpindle_" ParentNodeId="ns=1;i=1002">
    <DisplayName Locale="en">&lt;CncSpindle&gt;</DisplayName>
    <Description Locale="en">Optional place holder for CNC spindle objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7184</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7166</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7185</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7167</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7188</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7169</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7173</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7191</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7174</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7012</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7178</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7179</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7181</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7194</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7197</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7198</Reference>
      <Reference ReferenceType="HasModellingRule">i=11508</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=7184" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5030" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7166" BrowseName="1:ActGear" ParentNodeId="ns=1;i=5030" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGear</DisplayName>
    <Description Locale="en">Gear stage actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7185" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7186</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7187</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7186" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7185" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7185</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7187" BrowseName="EURange" ParentNodeId="ns=1;i=7185" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7185</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7167" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6057</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7168</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6057" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7167" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7167</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7168" BrowseName="EURange" ParentNodeId="ns=1;i=7167" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7167</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7188" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7189</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7190</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7189" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7188" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7188</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7190" BrowseName="EURange" ParentNodeId="ns=1;i=7188" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7188</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7169" BrowseName="1:ActSpeed" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActSpeed</DisplayName>
    <Description Locale="en">Speed actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7170</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7171</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7170" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7169" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7169</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7171" BrowseName="EURange" ParentNodeId="ns=1;i=7169" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7169</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7173" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5030" DataType="CncSpindleStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual spindle state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7191" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7192</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7193</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7192" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7191" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7191</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7193" BrowseName="EURange" ParentNodeId="ns=1;i=7191" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7191</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7174" BrowseName="1:ActTurnDirection" ParentNodeId="ns=1;i=5030" DataType="CncSpindleTurnDirection" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTurnDirection</DisplayName>
    <Description Locale="en">Turn direction actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7012" BrowseName="1:AnglePos" ParentNodeId="ns=1;i=5030" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AnglePos</DisplayName>
    <Description Locale="en">Spindle angular position values in case of interpolated (position controlled) spindle movement. Returns zeros in case of regular spindle operation (velocity controlled).</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7013</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7014</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7015</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7016</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7017</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7013" BrowseName="1:ActPos" ParentNodeId="ns=1;i=7012" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7014" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=7012" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7012</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7015" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=7012" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7012</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7016" BrowseName="1:EURange" ParentNodeId="ns=1;i=7012" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7012</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7017" BrowseName="1:RemDist" ParentNodeId="ns=1;i=7012" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7012</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7178" BrowseName="1:CmdGear" ParentNodeId="ns=1;i=5030" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdGear</DisplayName>
    <Description Locale="en">Gear stage setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7179" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7180</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7180" BrowseName="EURange" ParentNodeId="ns=1;i=7179" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7179</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7181" BrowseName="1:CmdSpeed" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdSpeed</DisplayName>
    <Description Locale="en">Speed setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7182</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7183</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7182" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7181" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7181</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7183" BrowseName="EURange" ParentNodeId="ns=1;i=7181" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7181</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7194" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5030" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7195</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7196</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7195" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7194" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7194</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7196" BrowseName="EURange" ParentNodeId="ns=1;i=7194" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7194</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7197" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5030" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7198" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5030" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5030</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6005" BrowseName="1:ActFeedrate" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActFeedrate</DisplayName>
    <Description Locale="en">Feedrate actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6010</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6006</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6010" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6005" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6005</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6006" BrowseName="EURange" ParentNodeId="ns=1;i=6005" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6005</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6028" BrowseName="1:ActGFunctions" ParentNodeId="ns=1;i=1002" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGFunctions</DisplayName>
    <Description Locale="en">Array of active G functions; there can be several G functions active at a time (modal and non-modal G functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6026" BrowseName="1:ActJogIncrement" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActJogIncrement</DisplayName>
    <Description Locale="en">Active JOG increment.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6155</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6027</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6155" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6026" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6026</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6027" BrowseName="EURange" ParentNodeId="ns=1;i=6026" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6026</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6682" BrowseName="1:ActMainProgramFile" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6694" BrowseName="1:ActMainProgramFileOffset" ParentNodeId="ns=1;i=1002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC main program file.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6688" BrowseName="1:ActMainProgramLine" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6031" BrowseName="1:ActMainProgramName" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramName</DisplayName>
    <Description Locale="en">Name of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6177" BrowseName="1:ActMFunctions" ParentNodeId="ns=1;i=1002" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMFunctions</DisplayName>
    <Description Locale="en">Array of active M functions: there can be several M functions active at a time (modal and non-modal M functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6029" BrowseName="1:ActModalOffsetFunction" ParentNodeId="ns=1;i=1002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActModalOffsetFunction</DisplayName>
    <Description Locale="en">Active zero offset function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6055" BrowseName="1:ActOperationMode" ParentNodeId="ns=1;i=1002" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOperationMode</DisplayName>
    <Description Locale="en">Channel's active mode of operation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6001" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Axis override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6011</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6011" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6001" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6002" BrowseName="EURange" ParentNodeId="ns=1;i=6001" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6001</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6033" BrowseName="1:ActProgramBlock" ParentNodeId="ns=1;i=1002" DataType="String" ValueRank="1" ArrayDimensions="3" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramBlock</DisplayName>
    <Description Locale="en">Block of lines containing the previous, actual and subsequent lines of a CNC part program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6034" BrowseName="1:ActProgramFile" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6032" BrowseName="1:ActProgramFileOffset" ParentNodeId="ns=1;i=1002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6047" BrowseName="1:ActProgramLine" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6030" BrowseName="1:ActProgramName" ParentNodeId="ns=1;i=1002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramName</DisplayName>
    <Description Locale="en">Name of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6023" BrowseName="1:ActProgramStatus" SymbolicName="ActProgStatus" ParentNodeId="ns=1;i=1002" DataType="CncChannelProgramStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramStatus</DisplayName>
    <Description Locale="en">Active channel program status</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">1</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6048" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=1002" DataType="CncChannelStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Active status of channel.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">2</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6049" BrowseName="1:BlockMode" ParentNodeId="ns=1;i=1002" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">BlockMode</DisplayName>
    <Description Locale="en">Block mode status (true in case of block mode is active, else false).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6007" BrowseName="1:CmdFeedrate" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdFeedrate</DisplayName>
    <Description Locale="en">Feedrate setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6012</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6008</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6012" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6007" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6007</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6008" BrowseName="EURange" ParentNodeId="ns=1;i=6007" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6007</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6543" BrowseName="1:CmdOperationMode" ParentNodeId="ns=1;i=1002" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOperationMode</DisplayName>
    <Description Locale="en">Channel’s mode of operation setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6003" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6013</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6004</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6013" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6003" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6004" BrowseName="EURange" ParentNodeId="ns=1;i=6003" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6024" BrowseName="1:DryRunFeed" ParentNodeId="ns=1;i=1002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">DryRunFeed</DisplayName>
    <Description Locale="en">Test feedrate.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6014</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6025</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6014" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6024" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6024</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6025" BrowseName="EURange" ParentNodeId="ns=1;i=6024" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6024</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6009" BrowseName="1:FeedHold" ParentNodeId="ns=1;i=1002" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">FeedHold</DisplayName>
    <Description Locale="en">Feed status (true in case of feed hold active, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6016" BrowseName="1:Id" ParentNodeId="ns=1;i=1002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Id</DisplayName>
    <Description Locale="en">Unique numeric channel identifier.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6037" BrowseName="1:PosTcpBcsA" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6052</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6053</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6830</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6882</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6054</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6052" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6037" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6037</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6053" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6037" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6037</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6830" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6037" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6037</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6882" BrowseName="1:EURange" ParentNodeId="ns=1;i=6037" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6037</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6054" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6037" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6037</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6159" BrowseName="1:PosTcpBcsB" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6162</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6163</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6833</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6885</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6164</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6162" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6159" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6159</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6163" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6159" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6159</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6833" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6159" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6159</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6885" BrowseName="1:EURange" ParentNodeId="ns=1;i=6159" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6159</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6164" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6159" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6159</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6166" BrowseName="1:PosTcpBcsC" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6167</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6178</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6834</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6886</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6184</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6167" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6166" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6166</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6178" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6166" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6166</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6834" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6166" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6166</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6886" BrowseName="1:EURange" ParentNodeId="ns=1;i=6166" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6166</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6184" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6166" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6166</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6168" BrowseName="1:PosTcpBcsX" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6170</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6192</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6835</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6887</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6193</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6170" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6168" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6168</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6192" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6168" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6168</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6835" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6168" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6168</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6887" BrowseName="1:EURange" ParentNodeId="ns=1;i=6168" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6168</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6193" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6168" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6168</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6172" BrowseName="1:PosTcpBcsY" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6181</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6203</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6836</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6888</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6229</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6181" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6172" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6172</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6203" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6172" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6172</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6836" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6172" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6172</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6888" BrowseName="1:EURange" ParentNodeId="ns=1;i=6172" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6172</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6229" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6172" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6172</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6183" BrowseName="1:PosTcpBcsZ" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6188</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6230</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6841</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6893</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6231</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6188" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6183" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6183</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6230" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6183" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6183</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6841" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6183" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6183</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6893" BrowseName="1:EURange" ParentNodeId="ns=1;i=6183" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6183</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6231" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6183" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6183</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6175" BrowseName="1:PosTcpWcsA" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6190</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6191</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6839</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6891</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6239</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6190" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6175" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6175</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6191" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6175" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6175</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6839" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6175" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6175</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6891" BrowseName="1:EURange" ParentNodeId="ns=1;i=6175" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6175</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6239" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6175" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6175</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6176" BrowseName="1:PosTcpWcsB" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6198</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6199</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6840</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6892</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6240</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6198" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6176" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6176</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6199" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6176" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6176</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6840" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6176" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6176</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6892" BrowseName="1:EURange" ParentNodeId="ns=1;i=6176" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6176</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6240" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6176" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6176</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6201" BrowseName="1:PosTcpWcsC" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6202</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6241</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6842</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6894</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6271</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6202" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6201" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6201</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6241" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6201" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6201</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6842" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6201" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6201</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6894" BrowseName="1:EURange" ParentNodeId="ns=1;i=6201" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6201</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6271" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6201" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6201</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6140" BrowseName="1:PosTcpWcsX" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6160</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6171</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6832</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6884</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6209</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6160" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6140" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6140</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6171" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6140" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6140</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6832" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6140" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6140</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6884" BrowseName="1:EURange" ParentNodeId="ns=1;i=6140" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6140</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6209" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6140" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6140</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6173" BrowseName="1:PosTcpWcsY" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6210</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6212</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6837</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6889</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6217</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6210" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6173" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6173</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6212" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6173" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6173</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6837" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6173" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6173</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6889" BrowseName="1:EURange" ParentNodeId="ns=1;i=6173" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6173</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6217" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6173" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6173</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6174" BrowseName="1:PosTcpWcsZ" ParentNodeId="ns=1;i=1002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6221</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6222</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6838</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6890</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6272</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6221" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6174" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6174</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6222" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6174" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6174</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6838" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6174" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6174</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6890" BrowseName="1:EURange" ParentNodeId="ns=1;i=6174" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6174</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6272" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6174" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6174</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6056" BrowseName="1:ToolId" ParentNodeId="ns=1;i=1002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ToolId</DisplayName>
    <Description Locale="en">ID of active tool; returns zero if no tool is present.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1002</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1003" BrowseName="1:CncDriveType" IsAbstract="true">
    <DisplayName Locale="en">CncDriveType</DisplayName>
    <Description Locale="en">Base component for CNC specific drive componentes (e.g. axis or spindle).</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.7.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6059</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6060</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6062</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6064</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6066</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">ns=1;i=1001</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6200</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6189</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;i=6059" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=1003" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6060" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=1003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6015</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6061</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6015" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6060" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6060</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6061" BrowseName="EURange" ParentNodeId="ns=1;i=6060" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6060</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6062" BrowseName="1:ActPower" ParentNodeId="ns=1;i=1003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6018</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6063</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6018" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6062" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6062</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6063" BrowseName="EURange" ParentNodeId="ns=1;i=6062" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6062</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6064" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=1003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6021</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6065</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6021" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6064" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6064</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6065" BrowseName="EURange" ParentNodeId="ns=1;i=6064" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6064</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6066" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=1003" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6036</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6067</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6036" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6066" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6066</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6067" BrowseName="EURange" ParentNodeId="ns=1;i=6066" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6066</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6200" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=1003" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6189" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=1003" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1004" BrowseName="1:CncAxisType">
    <DisplayName Locale="en">CncAxisType</DisplayName>
    <Description Locale="en">CNC axis component.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.8.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6102</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">ns=1;i=1003</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6182</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6211</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6041</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6039</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6100</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;i=6102" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=1004" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6182" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=1004" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6211" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=1004" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6041" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=1004" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6088</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6089</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6226</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6227</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6228</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6088" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6041" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6041</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6089" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6041" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6041</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6226" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6041" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6041</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6227" BrowseName="1:EURange" ParentNodeId="ns=1;i=6041" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6041</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6228" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6041" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6041</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6039" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=1004" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6086</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6087</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6204</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6213</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6218</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6086" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6039" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6039</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6087" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6039" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6039</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6204" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6039" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6039</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6213" BrowseName="1:EURange" ParentNodeId="ns=1;i=6039" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6039</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6218" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6039" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6039</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6100" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=1004" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6154</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6101</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1004</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6154" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6100" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6100</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6101" BrowseName="EURange" ParentNodeId="ns=1;i=6100" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6100</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1005" BrowseName="1:CncSpindleType">
    <DisplayName Locale="en">CncSpindleType</DisplayName>
    <Description Locale="en">CNC spindle component.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.9.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6128</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6700</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6120</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6135</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6132</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6072</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6130</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6702</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6122</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">ns=1;i=1003</Reference>
    </References>
  </UAObjectType>
  <UAVariable NodeId="ns=1;i=6128" BrowseName="1:ActGear" ParentNodeId="ns=1;i=1005" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGear</DisplayName>
    <Description Locale="en">Gear stage actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6700" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=1005" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6045</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6701</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6045" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6700" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6700</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6701" BrowseName="EURange" ParentNodeId="ns=1;i=6700" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6700</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6120" BrowseName="1:ActSpeed" ParentNodeId="ns=1;i=1005" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActSpeed</DisplayName>
    <Description Locale="en">Speed actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6161</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6121</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6161" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6120" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6120</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6121" BrowseName="EURange" ParentNodeId="ns=1;i=6120" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6120</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6135" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=1005" DataType="CncSpindleStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual spindle state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6132" BrowseName="1:ActTurnDirection" ParentNodeId="ns=1;i=1005" DataType="CncSpindleTurnDirection" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTurnDirection</DisplayName>
    <Description Locale="en">Turn direction actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6072" BrowseName="1:AnglePos" ParentNodeId="ns=1;i=1005" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AnglePos</DisplayName>
    <Description Locale="en">Spindle angular position values in case of interpolated (position controlled) spindle movement. Returns zeros in case of regular spindle operation (velocity controlled).</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6073</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6074</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6083</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6084</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6085</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6073" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6072" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6072</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6074" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6072" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6072</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6083" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6072" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6072</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6084" BrowseName="1:EURange" ParentNodeId="ns=1;i=6072" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6072</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6085" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6072" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6072</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6130" BrowseName="1:CmdGear" ParentNodeId="ns=1;i=1005" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdGear</DisplayName>
    <Description Locale="en">Gear stage setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6702" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=1005" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6706</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6706" BrowseName="EURange" ParentNodeId="ns=1;i=6702" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6702</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6122" BrowseName="1:CmdSpeed" ParentNodeId="ns=1;i=1005" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdSpeed</DisplayName>
    <Description Locale="en">Speed setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6169</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6123</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6169" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6122" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6122</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6123" BrowseName="EURange" ParentNodeId="ns=1;i=6122" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6122</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1007" BrowseName="1:CncInterfaceType">
    <DisplayName Locale="en">CncInterfaceType</DisplayName>
    <Description Locale="en">Entry point to CNC data interface.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.1.2</Documentation>
    <References>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1006</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5026</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5028</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=58</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5027</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6092</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6618</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6620</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6621</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6616</Reference>
    </References>
  </UAObjectType>
  <UAObject NodeId="ns=1;i=5026" BrowseName="1:CncAxisList" ParentNodeId="ns=1;i=1007">
    <DisplayName Locale="en">CncAxisList</DisplayName>
    <Description Locale="en">List of CNC axis objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1008</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5028" BrowseName="1:CncChannelList" ParentNodeId="ns=1;i=1007">
    <DisplayName Locale="en">CncChannelList</DisplayName>
    <Description Locale="en">List of CNC channel objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1010</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5027" BrowseName="1:CncSpindleList" ParentNodeId="ns=1;i=1007">
    <DisplayName Locale="en">CncSpindleList</DisplayName>
    <Description Locale="en">List of CNC spindle objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1009</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6092" BrowseName="1:CncTypeName" ParentNodeId="ns=1;i=1007" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>CncTypeName</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6618" BrowseName="1:Fix" ParentNodeId="ns=1;i=1007" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Fix</DisplayName>
    <Description Locale="en">Version of CNC interface considering changes in implementation (Bug Fix).</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1007</Reference>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6620" BrowseName="1:VendorName" ParentNodeId="ns=1;i=1007" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">VendorName</DisplayName>
    <Description Locale="en">Name of CNC system vendor. Format and content may be chosen by vendor.</Description>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1007</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6621" BrowseName="1:VendorRevision" ParentNodeId="ns=1;i=1007" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">VendorRevision</DisplayName>
    <Description Locale="en">Vendor revision of CNC interface. Format and content may be chosen by vendor.</Description>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1007</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6616" BrowseName="1:Version" ParentNodeId="ns=1;i=1007" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Version</DisplayName>
    <Description Locale="en">Version of CNC interface - corresponds to version of OPC UA companion standard.</Description>
    <References>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=1007</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAObjectType NodeId="ns=1;i=1009" BrowseName="1:CncSpindleListType">
    <DisplayName Locale="en">CncSpindleListType</DisplayName>
    <Description Locale="en">List of CNC spindle objects.</Description>
    <Documentation>https://reference.opcfoundation.org/v104/CNC/v100/docs/6.3.2</Documentation>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasSubtype" IsForward="false">i=58</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
    </References>
  </UAObjectType>
  <UAObject NodeId="ns=1;i=5002" BrowseName="1:&lt;CncSpindle&gt;" SymbolicName="S_CncSpindle_" ParentNodeId="ns=1;i=1009">
    <DisplayName Locale="en">&lt;CncSpindle&gt;</DisplayName>
    <Description Locale="en">CNC spindle object.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=1009</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6104</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6712</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6076</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6720</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6721</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6105</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6715</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6716</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6717</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6724</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6725</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6726</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6576</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6707</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6108</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6943</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6945</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6719</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6944</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6718</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6946</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6077</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6081</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6111</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6082</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6124</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6947</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6948</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6091</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6627</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6710</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6096</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6114</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6951</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6954</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6117</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6118</Reference>
      <Reference ReferenceType="HasModellingRule">i=11508</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6957</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6104" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5002" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6712" BrowseName="1:ActFeedrate" ParentNodeId="ns=1;i=5002" DataType="Double">
    <DisplayName Locale="en">ActFeedrate</DisplayName>
    <Description Locale="en">Feedrate actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6713</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6714</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6713" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6712" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6712</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6714" BrowseName="EURange" ParentNodeId="ns=1;i=6712" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6712</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6076" BrowseName="1:ActGear" ParentNodeId="ns=1;i=5002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGear</DisplayName>
    <Description Locale="en">Gear stage actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6720" BrowseName="1:ActGFunctions" ParentNodeId="ns=1;i=5002" DataType="UInt32" ValueRank="1">
    <DisplayName Locale="en">ActGFunctions</DisplayName>
    <Description Locale="en">Active G function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6721" BrowseName="1:ActJogIncrement" ParentNodeId="ns=1;i=5002" DataType="Double">
    <DisplayName Locale="en">ActJogIncrement</DisplayName>
    <Description Locale="en">Active JOG increment.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6722</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6723</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6722" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6721" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6721</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6723" BrowseName="EURange" ParentNodeId="ns=1;i=6721" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6721</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6105" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6106</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6107</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6106" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6105" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6105</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6107" BrowseName="EURange" ParentNodeId="ns=1;i=6105" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6105</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6715" BrowseName="1:ActMainProgramFile" ParentNodeId="ns=1;i=5002" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6716" BrowseName="1:ActMainProgramFileOffset" ParentNodeId="ns=1;i=5002" DataType="UInt32">
    <DisplayName Locale="en">ActMainProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC main program file.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6717" BrowseName="1:ActMainProgramLine" ParentNodeId="ns=1;i=5002" DataType="String">
    <DisplayName Locale="en">ActMainProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6724" BrowseName="1:ActMainProgramName" ParentNodeId="ns=1;i=5002" DataType="String">
    <DisplayName Locale="en">ActMainProgramName</DisplayName>
    <Description Locale="en">Name of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6725" BrowseName="1:ActMFunctions" ParentNodeId="ns=1;i=5002" DataType="UInt32" ValueRank="1">
    <DisplayName Locale="en">ActMFunctions</DisplayName>
    <Description Locale="en">Active M function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6726" BrowseName="1:ActModalOffsetFunction" ParentNodeId="ns=1;i=5002" DataType="UInt32">
    <DisplayName Locale="en">ActModalOffsetFunction</DisplayName>
    <Description Locale="en">active zero offset function</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6576" BrowseName="1:ActOperationMode" ParentNodeId="ns=1;i=5002" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>ActOperationMode</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6707" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6051</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6708</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6051" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6707" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasModellingRule">i=80</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6707</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6708" BrowseName="EURange" ParentNodeId="ns=1;i=6707" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6707</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6108" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6109</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6110</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6109" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6108" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6108</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6110" BrowseName="EURange" ParentNodeId="ns=1;i=6108" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6108</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6943" BrowseName="1:ActProgramBlock" ParentNodeId="ns=1;i=5002" DataType="String" ValueRank="1" ArrayDimensions="3">
    <DisplayName Locale="en">ActProgramBlock</DisplayName>
    <Description Locale="en">previous, actual and subsequent CNC program lines</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6945" BrowseName="1:ActProgramFile" ParentNodeId="ns=1;i=5002" DataType="String">
    <DisplayName Locale="en">ActProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6719" BrowseName="1:ActProgramFileOffset" ParentNodeId="ns=1;i=5002" DataType="UInt32">
    <DisplayName Locale="en">ActProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6944" BrowseName="1:ActProgramLine" ParentNodeId="ns=1;i=5002" DataType="String">
    <DisplayName Locale="en">ActProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6718" BrowseName="1:ActProgramName" ParentNodeId="ns=1;i=5002" DataType="String">
    <DisplayName Locale="en">ActProgramName</DisplayName>
    <Description Locale="en">Name of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6946" BrowseName="1:ActProgramStatus" ParentNodeId="ns=1;i=5002" DataType="CncChannelProgramStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgStatus</DisplayName>
    <Description Locale="en">Active channel program status</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">1</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6077" BrowseName="1:ActSpeed" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActSpeed</DisplayName>
    <Description Locale="en">Speed actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6078</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6079</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6078" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6077" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6077</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6079" BrowseName="EURange" ParentNodeId="ns=1;i=6077" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6077</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6081" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5002" DataType="CncSpindleStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual spindle state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6111" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6112</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6113</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6112" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6111" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6111</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6113" BrowseName="EURange" ParentNodeId="ns=1;i=6111" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6111</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6082" BrowseName="1:ActTurnDirection" ParentNodeId="ns=1;i=5002" DataType="CncSpindleTurnDirection" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTurnDirection</DisplayName>
    <Description Locale="en">Turn direction actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6124" BrowseName="1:AnglePos" ParentNodeId="ns=1;i=5002" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AnglePos</DisplayName>
    <Description Locale="en">Spindle angular position values in case of interpolated (position controlled) spindle movement. Returns zeros in case of regular spindle operation (velocity controlled).</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6125</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6126</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6127</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6157</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6165</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6125" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6124" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6124</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6126" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6124" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6124</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6127" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6124" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6124</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6157" BrowseName="1:EURange" ParentNodeId="ns=1;i=6124" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6124</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6165" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6124" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6124</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6947" BrowseName="1:BlockMode" ParentNodeId="ns=1;i=5002" DataType="Boolean">
    <DisplayName Locale="en">BlockMode</DisplayName>
    <Description Locale="en">block mode active</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6948" BrowseName="1:CmdFeedrate" ParentNodeId="ns=1;i=5002" DataType="Double">
    <DisplayName Locale="en">CmdFeedrate</DisplayName>
    <Description Locale="en">feedrate setpoint value</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6949</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6950</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6949" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6948" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6948</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6950" BrowseName="EURange" ParentNodeId="ns=1;i=6948" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6948</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6091" BrowseName="1:CmdGear" ParentNodeId="ns=1;i=5002" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdGear</DisplayName>
    <Description Locale="en">Gear stage setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6627" BrowseName="1:CmdOperationMode" ParentNodeId="ns=1;i=5002" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>CmdOperationMode</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6710" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6711</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6711" BrowseName="EURange" ParentNodeId="ns=1;i=6710" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6710</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6096" BrowseName="1:CmdSpeed" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdSpeed</DisplayName>
    <Description Locale="en">Speed setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6097</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6103</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6097" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6096" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6096</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6103" BrowseName="EURange" ParentNodeId="ns=1;i=6096" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6096</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6114" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5002" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6115</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6116</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6115" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6114" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6114</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6116" BrowseName="EURange" ParentNodeId="ns=1;i=6114" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6114</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6951" BrowseName="1:DryRunFeed" ParentNodeId="ns=1;i=5002" DataType="Double">
    <DisplayName Locale="en">DryRunFeed</DisplayName>
    <Description Locale="en">test feedrate</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6952</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6953</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6952" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6951" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6951</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6953" BrowseName="EURange" ParentNodeId="ns=1;i=6951" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6951</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6954" BrowseName="1:FeedHold" ParentNodeId="ns=1;i=5002" DataType="Boolean">
    <DisplayName Locale="en">FeedHold</DisplayName>
    <Description Locale="en">feed hold active</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6117" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5002" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6118" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5002" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6957" BrowseName="1:ToolId" ParentNodeId="ns=1;i=5002" DataType="UInt32">
    <DisplayName Locale="en">ToolId</DisplayName>
    <Description Locale="en">active tool ID</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasModellingRule">i=78</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5002</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;i=5008" BrowseName="1:test">
    <DisplayName>test</DisplayName>
    <References>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1006</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5009</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5010</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1007</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=5016</Reference>
      <Reference ReferenceType="Organizes" IsForward="false">i=85</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6075</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6093</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6094</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5009" BrowseName="1:CncAxisList" ParentNodeId="ns=1;i=5008">
    <DisplayName Locale="en">CncAxisList</DisplayName>
    <Description Locale="en">List of CNC axis objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5008</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1008</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5010" BrowseName="1:CncChannelList" ParentNodeId="ns=1;i=5008">
    <DisplayName Locale="en">CncChannelList</DisplayName>
    <Description Locale="en">List of CNC channel objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5008</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1010</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5016" BrowseName="1:CncSpindleList" ParentNodeId="ns=1;i=5008">
    <DisplayName Locale="en">CncSpindleList</DisplayName>
    <Description Locale="en">List of CNC spindle objects.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5008</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1009</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6075" BrowseName="1:VendorName" ParentNodeId="ns=1;i=5008" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">VendorName</DisplayName>
    <Description Locale="en">Name of CNC system vendor. Format and content may be chosen by vendor.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5008</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6093" BrowseName="1:VendorRevision" ParentNodeId="ns=1;i=5008" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">VendorRevision</DisplayName>
    <Description Locale="en">Vendor revision of CNC interface. Format and content may be chosen by vendor.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5008</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6094" BrowseName="1:Version" ParentNodeId="ns=1;i=5008" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Version</DisplayName>
    <Description Locale="en">Version of CNC interface - corresponds to version of OPC UA companion standard.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5008</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;i=5001" BrowseName="Default Binary" SymbolicName="DefaultBinary">
    <DisplayName>Default Binary</DisplayName>
    <References>
      <Reference ReferenceType="HasDescription">ns=1;i=6042</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=76</Reference>
      <Reference ReferenceType="HasEncoding" IsForward="false">ns=1;i=3007</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5004" BrowseName="1:Axes">
    <DisplayName>Axes</DisplayName>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=61</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5005" BrowseName="1:Spindles">
    <DisplayName>Spindles</DisplayName>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=61</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5006" BrowseName="1:Channels">
    <DisplayName>Channels</DisplayName>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=61</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5007" BrowseName="Default XML" SymbolicName="DefaultXml">
    <DisplayName>Default XML</DisplayName>
    <References>
      <Reference ReferenceType="HasDescription">ns=1;i=6043</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=76</Reference>
      <Reference ReferenceType="HasEncoding" IsForward="false">ns=1;i=3007</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5011" BrowseName="1:X">
    <DisplayName>X</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6250</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6251</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6254</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6232</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6257</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6260</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6263</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6245</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6246</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6264</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6265</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6307</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6247</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5012" BrowseName="1:Y">
    <DisplayName>Y</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6292</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6293</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6296</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6274</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6299</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6302</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6305</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6287</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6288</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6306</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6349</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6391</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6289</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5013" BrowseName="1:Z">
    <DisplayName>Z</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6334</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6335</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6338</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6316</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6341</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6344</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6347</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6329</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6330</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6348</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6399</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6437</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6331</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5014" BrowseName="1:X2">
    <DisplayName>X2</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6376</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6377</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6380</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6358</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6383</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6386</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6389</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6371</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6372</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6390</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6475</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6630</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6373</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5015" BrowseName="1:Y2">
    <DisplayName>Y2</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6736</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6737</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6740</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6549</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6743</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6746</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6749</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6731</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6732</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6750</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6825</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6932</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6733</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5020" BrowseName="1:X">
    <DisplayName Locale="en">X</DisplayName>
    <Description Locale="en">X Axis</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6424</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6425</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6428</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6408</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6431</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6434</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6205</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6185</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6214</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6194</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6963</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6969</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6421</Reference>
      <Reference ReferenceType="Organizes" IsForward="false">ns=1;i=5023</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5021" BrowseName="1:Y">
    <DisplayName Locale="en">Y</DisplayName>
    <Description Locale="en">Y Axis</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6462</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6463</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6466</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6446</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6469</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6472</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6206</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6186</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6215</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6195</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6975</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6982</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6459</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5022" BrowseName="1:Z">
    <DisplayName Locale="en">Z</DisplayName>
    <Description Locale="en">Z Axis</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6500</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6501</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6504</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6484</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6507</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6510</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6207</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6187</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6216</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6196</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6988</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6994</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6497</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5023" BrowseName="1:Channel_1">
    <DisplayName>Channel_1</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6513</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6519</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6520</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6686</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6698</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6692</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6523</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6179</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6524</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7098</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6525</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6528</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6530</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6518</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6529</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6517</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6219</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6531</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6532</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6533</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7100</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6536</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1002</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6539</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6542</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6019</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6071</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6677</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6681</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6691</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6704</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6751</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6755</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6759</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6763</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6767</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6771</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6775</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6545</Reference>
      <Reference ReferenceType="Organizes">ns=1;i=5020</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5024" BrowseName="1:Channel_2">
    <DisplayName>Channel_2</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6546</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6552</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6553</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6687</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6699</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6693</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6556</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6180</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6557</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7101</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6558</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6561</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6563</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6551</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6562</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6550</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6220</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6564</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6565</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6566</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7103</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6569</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1002</Reference>
      <Reference ReferenceType="GeneratesEvent">ns=1;i=1011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6572</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6575</Reference>
      <Reference ReferenceType="GeneratesEvent">i=2133</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6020</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6141</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6779</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6784</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6788</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6792</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6796</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6800</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6804</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6808</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6812</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6817</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6821</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6578</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5025" BrowseName="1:Q">
    <DisplayName>Q</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6601</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6583</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6602</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7028</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6605</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6584</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6588</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6608</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6147</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6579</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6144</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7030</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6598</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6611</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1005</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6208</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6197</Reference>
    </References>
  </UAObject>
  <UAObject NodeId="ns=1;i=5032" BrowseName="1:X">
    <DisplayName>X</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7139</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7140</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7163</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7120</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7175</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7199</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7202</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7121</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7122</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7203</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7123</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7129</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7136</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;i=6019" BrowseName="1:Id" ParentNodeId="ns=1;i=5023" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Id</DisplayName>
    <Description Locale="en">Unique numeric channel identifier.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6020" BrowseName="1:Id" ParentNodeId="ns=1;i=5024" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">Id</DisplayName>
    <Description Locale="en">Unique numeric channel identifier.</Description>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6071" BrowseName="1:PosTcpBcsA" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6080</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6090</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6855</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6906</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6136</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6080" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6071" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6071</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6090" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6071" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6071</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6136" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6071" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6071</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6141" BrowseName="1:PosTcpBcsA" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6143</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6156</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6869</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6918</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6158</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6143" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6141" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6141</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6144" BrowseName="1:CmdGear" ParentNodeId="ns=1;i=5025" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdGear</DisplayName>
    <Description Locale="en">Gear stage setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6147" BrowseName="1:ActTurnDirection" ParentNodeId="ns=1;i=5025" DataType="CncSpindleTurnDirection" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTurnDirection</DisplayName>
    <Description Locale="en">Turn direction actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6156" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6141" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6141</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6158" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6141" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6141</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6179" BrowseName="1:ActMFunctions" ParentNodeId="ns=1;i=5023" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMFunctions</DisplayName>
    <Description Locale="en">Array of active M functions: there can be several M functions active at a time (modal and non-modal M functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6180" BrowseName="1:ActMFunctions" ParentNodeId="ns=1;i=5024" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMFunctions</DisplayName>
    <Description Locale="en">Array of active M functions: there can be several M functions active at a time (modal and non-modal M functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6185" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5020" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6186" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5021" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6187" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5022" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6194" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5020" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6195" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5021" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6196" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5022" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6197" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5025" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6205" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5020" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6206" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5021" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6207" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5022" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6208" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5025" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6214" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5020" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6215" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5021" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6216" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5022" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6219" BrowseName="1:ActProgramStatus" ParentNodeId="ns=1;i=5023" DataType="CncChannelProgramStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramStatus</DisplayName>
    <Description Locale="en">Active channel program status</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">1</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6220" BrowseName="1:ActProgramStatus" ParentNodeId="ns=1;i=5024" DataType="CncChannelProgramStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramStatus</DisplayName>
    <Description Locale="en">Active channel program status</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">1</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6232" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5011" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6245" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5011" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6246" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5011" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6247" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5011" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6248</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6249</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6248" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6247" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6247</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6249" BrowseName="EURange" ParentNodeId="ns=1;i=6247" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6247</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6250" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5011" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6251" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5011" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6252</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6253</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6252" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6251" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6251</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6253" BrowseName="EURange" ParentNodeId="ns=1;i=6251" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6251</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6254" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5011" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6255</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6256</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6255" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6254" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6254</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6256" BrowseName="EURange" ParentNodeId="ns=1;i=6254" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6254</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6257" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5011" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6258</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6259</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6258" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6257" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6257</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6259" BrowseName="EURange" ParentNodeId="ns=1;i=6257" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6257</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6260" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5011" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6261</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6262</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6261" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6260" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6260</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6262" BrowseName="EURange" ParentNodeId="ns=1;i=6260" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6260</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6263" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5011" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6264" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5011" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6265" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5011" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6266</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6267</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6268</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6269</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6270</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6266" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6265" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6265</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6267" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6265" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6265</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6268" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6265" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6265</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6269" BrowseName="1:EURange" ParentNodeId="ns=1;i=6265" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6265</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6270" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6265" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6265</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6274" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5012" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6287" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5012" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6288" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5012" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6289" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5012" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6290</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6291</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6290" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6289" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6289</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6291" BrowseName="EURange" ParentNodeId="ns=1;i=6289" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6289</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6292" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5012" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6293" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5012" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6294</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6295</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6294" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6293" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6293</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6295" BrowseName="EURange" ParentNodeId="ns=1;i=6293" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6293</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6296" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5012" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6297</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6298</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6297" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6296" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6296</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6298" BrowseName="EURange" ParentNodeId="ns=1;i=6296" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6296</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6299" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5012" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6300</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6301</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6300" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6299" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6299</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6301" BrowseName="EURange" ParentNodeId="ns=1;i=6299" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6299</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6302" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5012" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6303</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6304</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6303" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6302" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6302</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6304" BrowseName="EURange" ParentNodeId="ns=1;i=6302" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6302</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6305" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5012" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6306" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5012" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6307" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5011" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6308</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6309</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6310</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6311</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5011</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6312</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6308" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6307" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6307</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6309" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6307" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6307</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6310" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6307" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6307</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6311" BrowseName="1:EURange" ParentNodeId="ns=1;i=6307" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6307</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6312" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6307" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6307</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6316" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5013" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6329" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5013" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6330" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5013" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6331" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5013" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6332</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6333</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6332" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6331" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6331</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6333" BrowseName="EURange" ParentNodeId="ns=1;i=6331" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6331</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6334" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5013" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6335" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5013" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6336</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6337</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6336" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6335" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6335</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6337" BrowseName="EURange" ParentNodeId="ns=1;i=6335" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6335</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6338" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5013" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6339</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6340</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6339" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6338" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6338</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6340" BrowseName="EURange" ParentNodeId="ns=1;i=6338" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6338</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6341" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5013" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6342</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6343</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6342" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6341" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6341</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6343" BrowseName="EURange" ParentNodeId="ns=1;i=6341" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6341</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6344" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5013" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6345</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6346</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6345" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6344" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6344</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6346" BrowseName="EURange" ParentNodeId="ns=1;i=6344" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6344</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6347" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5013" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6348" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5013" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6349" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5012" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6350</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6351</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6352</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6353</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6354</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6350" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6349" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6349</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6351" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6349" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6349</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6352" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6349" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6349</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6353" BrowseName="1:EURange" ParentNodeId="ns=1;i=6349" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6349</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6354" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6349" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6349</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6358" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5014" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6371" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5014" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6372" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5014" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6373" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5014" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6374</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6375</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6374" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6373" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6373</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6375" BrowseName="EURange" ParentNodeId="ns=1;i=6373" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6373</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6376" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5014" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6377" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5014" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6378</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6379</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6378" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6377" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6377</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6379" BrowseName="EURange" ParentNodeId="ns=1;i=6377" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6377</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6380" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5014" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6381</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6382</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6381" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6380" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6380</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6382" BrowseName="EURange" ParentNodeId="ns=1;i=6380" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6380</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6383" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5014" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6384</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6385</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6384" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6383" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6383</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6385" BrowseName="EURange" ParentNodeId="ns=1;i=6383" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6383</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6386" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5014" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6387</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6388</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6387" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6386" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6386</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6388" BrowseName="EURange" ParentNodeId="ns=1;i=6386" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6386</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6389" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5014" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6390" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5014" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6391" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5012" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6392</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6393</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6394</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6395</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5012</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6396</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6392" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6391" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6391</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6393" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6391" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6391</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6394" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6391" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6391</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6395" BrowseName="1:EURange" ParentNodeId="ns=1;i=6391" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6391</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6396" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6391" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6391</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6399" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5013" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6400</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6401</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6402</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6403</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6404</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6400" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6399" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6399</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6401" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6399" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6399</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6402" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6399" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6399</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6403" BrowseName="1:EURange" ParentNodeId="ns=1;i=6399" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6399</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6404" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6399" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6399</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6408" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5020" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6421" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5020" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6422</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6423</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6422" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6421" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6421</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6423" BrowseName="EURange" ParentNodeId="ns=1;i=6421" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6421</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6424" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5020" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6425" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5020" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6426</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6427</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6426" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6425" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6425</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6427" BrowseName="EURange" ParentNodeId="ns=1;i=6425" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6425</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6428" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5020" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6429</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6430</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6429" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6428" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6428</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6430" BrowseName="EURange" ParentNodeId="ns=1;i=6428" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6428</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6431" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5020" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6432</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6433</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6432" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6431" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6431</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6433" BrowseName="EURange" ParentNodeId="ns=1;i=6431" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6431</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6434" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5020" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6435</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6436</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6435" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6434" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6434</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6436" BrowseName="EURange" ParentNodeId="ns=1;i=6434" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6434</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6437" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5013" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6438</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6439</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6440</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6441</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5013</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6442</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6438" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6437" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6437</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6439" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6437" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6437</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6440" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6437" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6437</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6441" BrowseName="1:EURange" ParentNodeId="ns=1;i=6437" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6437</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6442" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6437" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6437</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6446" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5021" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6459" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5021" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6460</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6461</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6460" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6459" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6459</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6461" BrowseName="EURange" ParentNodeId="ns=1;i=6459" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6459</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6462" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5021" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6463" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5021" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6464</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6465</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6464" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6463" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6463</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6465" BrowseName="EURange" ParentNodeId="ns=1;i=6463" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6463</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6466" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5021" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6467</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6468</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6467" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6466" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6466</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6468" BrowseName="EURange" ParentNodeId="ns=1;i=6466" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6466</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6469" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5021" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6470</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6471</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6470" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6469" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6469</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6471" BrowseName="EURange" ParentNodeId="ns=1;i=6469" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6469</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6472" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5021" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6473</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6474</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6473" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6472" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6472</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6474" BrowseName="EURange" ParentNodeId="ns=1;i=6472" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6472</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6475" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5014" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6476</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6477</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6478</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6479</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6480</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6476" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6475" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6475</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6477" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6475" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6475</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6478" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6475" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6475</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6479" BrowseName="1:EURange" ParentNodeId="ns=1;i=6475" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6475</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6480" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6475" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6475</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6484" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5022" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6497" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5022" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6498</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6499</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6498" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6497" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6497</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6499" BrowseName="EURange" ParentNodeId="ns=1;i=6497" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6497</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6500" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5022" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6501" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5022" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6502</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6503</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6502" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6501" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6501</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6503" BrowseName="EURange" ParentNodeId="ns=1;i=6501" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6501</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6504" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5022" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6505</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6506</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6505" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6504" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6504</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6506" BrowseName="EURange" ParentNodeId="ns=1;i=6504" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6504</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6507" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5022" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6508</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6509</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6508" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6507" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6507</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6509" BrowseName="EURange" ParentNodeId="ns=1;i=6507" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6507</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6510" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5022" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6511</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6512</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6511" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6510" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6510</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6512" BrowseName="EURange" ParentNodeId="ns=1;i=6510" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6510</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6513" BrowseName="1:ActFeedrate" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActFeedrate</DisplayName>
    <Description Locale="en">Feedrate actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6514</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6515</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6514" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6513" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6513</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6515" BrowseName="EURange" ParentNodeId="ns=1;i=6513" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6513</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6517" BrowseName="1:ActProgramName" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramName</DisplayName>
    <Description Locale="en">Name of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6518" BrowseName="1:ActProgramFileOffset" ParentNodeId="ns=1;i=5023" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6519" BrowseName="1:ActGFunctions" ParentNodeId="ns=1;i=5023" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGFunctions</DisplayName>
    <Description Locale="en">Array of active G functions; there can be several G functions active at a time (modal and non-modal G functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6520" BrowseName="1:ActJogIncrement" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActJogIncrement</DisplayName>
    <Description Locale="en">Active JOG increment.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6521</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6522</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6521" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6520" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6520</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6522" BrowseName="EURange" ParentNodeId="ns=1;i=6520" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6520</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6523" BrowseName="1:ActMainProgramName" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramName</DisplayName>
    <Description Locale="en">Name of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6524" BrowseName="1:ActModalOffsetFunction" ParentNodeId="ns=1;i=5023" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActModalOffsetFunction</DisplayName>
    <Description Locale="en">Active zero offset function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6525" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Axis override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6526</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6527</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6526" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6525" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6525</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6527" BrowseName="EURange" ParentNodeId="ns=1;i=6525" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6525</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6528" BrowseName="1:ActProgramBlock" ParentNodeId="ns=1;i=5023" DataType="String" ValueRank="1" ArrayDimensions="3" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramBlock</DisplayName>
    <Description Locale="en">Block of lines containing the previous, actual and subsequent lines of a CNC part program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6529" BrowseName="1:ActProgramLine" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6530" BrowseName="1:ActProgramFile" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6531" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5023" DataType="CncChannelStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Active status of channel.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">2</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6532" BrowseName="1:BlockMode" ParentNodeId="ns=1;i=5023" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">BlockMode</DisplayName>
    <Description Locale="en">Block mode status (true in case of block mode is active, else false).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6533" BrowseName="1:CmdFeedrate" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdFeedrate</DisplayName>
    <Description Locale="en">Feedrate setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6534</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6535</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6534" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6533" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6533</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6535" BrowseName="EURange" ParentNodeId="ns=1;i=6533" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6533</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6536" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6537</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6538</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6537" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6536" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6536</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6538" BrowseName="EURange" ParentNodeId="ns=1;i=6536" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6536</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6539" BrowseName="1:DryRunFeed" ParentNodeId="ns=1;i=5023" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">DryRunFeed</DisplayName>
    <Description Locale="en">Test feedrate.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6540</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6541</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6540" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6539" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6539</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6541" BrowseName="EURange" ParentNodeId="ns=1;i=6539" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6539</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6542" BrowseName="1:FeedHold" ParentNodeId="ns=1;i=5023" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">FeedHold</DisplayName>
    <Description Locale="en">Feed status (true in case of feed hold active, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6545" BrowseName="1:ToolId" ParentNodeId="ns=1;i=5023" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ToolId</DisplayName>
    <Description Locale="en">ID of active tool; returns zero if no tool is present.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6546" BrowseName="1:ActFeedrate" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActFeedrate</DisplayName>
    <Description Locale="en">Feedrate actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6547</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6548</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6547" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6546" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6546</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6548" BrowseName="EURange" ParentNodeId="ns=1;i=6546" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6546</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6549" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5015" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6550" BrowseName="1:ActProgramName" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramName</DisplayName>
    <Description Locale="en">Name of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6551" BrowseName="1:ActProgramFileOffset" ParentNodeId="ns=1;i=5024" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6552" BrowseName="1:ActGFunctions" ParentNodeId="ns=1;i=5024" DataType="UInt32" ValueRank="1" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGFunctions</DisplayName>
    <Description Locale="en">Array of active G functions; there can be several G functions active at a time (modal and non-modal G functions).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfUInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6553" BrowseName="1:ActJogIncrement" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActJogIncrement</DisplayName>
    <Description Locale="en">Active JOG increment.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6554</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6555</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6554" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6553" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6553</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6555" BrowseName="EURange" ParentNodeId="ns=1;i=6553" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6553</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6556" BrowseName="1:ActMainProgramName" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramName</DisplayName>
    <Description Locale="en">Name of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6557" BrowseName="1:ActModalOffsetFunction" ParentNodeId="ns=1;i=5024" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActModalOffsetFunction</DisplayName>
    <Description Locale="en">Active zero offset function.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6558" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Axis override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6559</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6560</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6559" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6558" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6558</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6560" BrowseName="EURange" ParentNodeId="ns=1;i=6558" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6558</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6561" BrowseName="1:ActProgramBlock" ParentNodeId="ns=1;i=5024" DataType="String" ValueRank="1" ArrayDimensions="3" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramBlock</DisplayName>
    <Description Locale="en">Block of lines containing the previous, actual and subsequent lines of a CNC part program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:ListOfString xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd" />
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6562" BrowseName="1:ActProgramLine" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC program (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6563" BrowseName="1:ActProgramFile" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC program file (main or subprogram).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6564" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5024" DataType="CncChannelStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Active status of channel.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">2</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6565" BrowseName="1:BlockMode" ParentNodeId="ns=1;i=5024" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">BlockMode</DisplayName>
    <Description Locale="en">Block mode status (true in case of block mode is active, else false).</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6566" BrowseName="1:CmdFeedrate" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdFeedrate</DisplayName>
    <Description Locale="en">Feedrate setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6567</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6568</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6567" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6566" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6566</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6568" BrowseName="EURange" ParentNodeId="ns=1;i=6566" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6566</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6569" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6570</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6571</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6570" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6569" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6569</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6571" BrowseName="EURange" ParentNodeId="ns=1;i=6569" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6569</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6572" BrowseName="1:DryRunFeed" ParentNodeId="ns=1;i=5024" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">DryRunFeed</DisplayName>
    <Description Locale="en">Test feedrate.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6573</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6574</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6573" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6572" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6572</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4732977</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm/min</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre per minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6574" BrowseName="EURange" ParentNodeId="ns=1;i=6572" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6572</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6575" BrowseName="1:FeedHold" ParentNodeId="ns=1;i=5024" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">FeedHold</DisplayName>
    <Description Locale="en">Feed status (true in case of feed hold active, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6578" BrowseName="1:ToolId" ParentNodeId="ns=1;i=5024" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ToolId</DisplayName>
    <Description Locale="en">ID of active tool; returns zero if no tool is present.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6579" BrowseName="1:AnglePos" ParentNodeId="ns=1;i=5025" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">AnglePos</DisplayName>
    <Description Locale="en">Spindle angular position values in case of interpolated (position controlled) spindle movement. Returns zeros in case of regular spindle operation (velocity controlled).</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6580</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6581</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6592</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6593</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6594</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6580" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6579" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6579</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6581" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6579" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6579</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6583" BrowseName="1:ActGear" ParentNodeId="ns=1;i=5025" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActGear</DisplayName>
    <Description Locale="en">Gear stage actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6584" BrowseName="1:ActSpeed" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActSpeed</DisplayName>
    <Description Locale="en">Speed actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6585</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6586</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6585" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6584" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6584</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6586" BrowseName="EURange" ParentNodeId="ns=1;i=6584" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6584</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6588" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5025" DataType="CncSpindleStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual spindle state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6592" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6579" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6579</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6593" BrowseName="1:EURange" ParentNodeId="ns=1;i=6579" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6579</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6594" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6579" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6579</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6598" BrowseName="1:CmdSpeed" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdSpeed</DisplayName>
    <Description Locale="en">Speed setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6599</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6600</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6599" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6598" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6598</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>4405556</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>min⁻¹</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>reciprocal minute</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6600" BrowseName="EURange" ParentNodeId="ns=1;i=6598" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6598</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6601" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5025" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6602" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6603</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6604</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6603" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6602" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6602</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6604" BrowseName="EURange" ParentNodeId="ns=1;i=6602" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6602</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6605" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6606</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6607</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6606" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6605" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6605</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6607" BrowseName="EURange" ParentNodeId="ns=1;i=6605" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6605</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6608" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6609</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6610</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6609" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6608" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6608</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6610" BrowseName="EURange" ParentNodeId="ns=1;i=6608" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6608</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6611" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6612</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6613</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6612" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6611" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6611</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6613" BrowseName="EURange" ParentNodeId="ns=1;i=6611" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6611</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6630" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5014" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6631</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6632</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6633</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6634</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5014</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6635</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6631" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6630" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6630</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6632" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6630" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6630</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6633" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6630" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6630</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6634" BrowseName="1:EURange" ParentNodeId="ns=1;i=6630" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6630</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6635" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6630" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6630</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6677" BrowseName="1:PosTcpBcsB" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6678</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6679</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6856</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6907</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6680</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6678" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6677" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6677</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6679" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6677" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6677</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6680" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6677" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6677</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6681" BrowseName="1:PosTcpBcsC" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6684</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6685</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6857</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6908</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6690</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6684" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6681" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6681</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6685" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6681" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6681</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6686" BrowseName="1:ActMainProgramFile" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6687" BrowseName="1:ActMainProgramFile" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFile</DisplayName>
    <Description Locale="en">Path of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6690" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6681" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6681</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6691" BrowseName="1:PosTcpBcsX" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6696</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6697</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6858</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6909</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6703</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6692" BrowseName="1:ActMainProgramLine" ParentNodeId="ns=1;i=5023" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6693" BrowseName="1:ActMainProgramLine" ParentNodeId="ns=1;i=5024" DataType="String" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramLine</DisplayName>
    <Description Locale="en">Line number of active CNC main program.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:String xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
      </uax:String>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6696" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6691" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6691</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6697" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6691" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6691</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6698" BrowseName="1:ActMainProgramFileOffset" ParentNodeId="ns=1;i=5023" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC main program file.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6699" BrowseName="1:ActMainProgramFileOffset" ParentNodeId="ns=1;i=5024" DataType="UInt32" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActMainProgramFileOffset</DisplayName>
    <Description Locale="en">File offset of active CNC main program file.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:UInt32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:UInt32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6703" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6691" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6691</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6704" BrowseName="1:PosTcpBcsY" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6705</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6709</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6859</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6910</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6727</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6705" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6704" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6704</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6709" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6704" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6704</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6727" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6704" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6704</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6731" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5015" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6732" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5015" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6733" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5015" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6734</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6735</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6734" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6733" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6733</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6735" BrowseName="EURange" ParentNodeId="ns=1;i=6733" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6733</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6736" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5015" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6737" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5015" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6738</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6739</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6738" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6737" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6737</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6739" BrowseName="EURange" ParentNodeId="ns=1;i=6737" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6737</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6740" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5015" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6741</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6742</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6741" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6740" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6740</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6742" BrowseName="EURange" ParentNodeId="ns=1;i=6740" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6740</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6743" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5015" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6744</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6745</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6744" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6743" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6743</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6745" BrowseName="EURange" ParentNodeId="ns=1;i=6743" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6743</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6746" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5015" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6747</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6748</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6747" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=6746" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6746</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6748" BrowseName="EURange" ParentNodeId="ns=1;i=6746" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6746</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6749" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5015" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6750" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5015" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6751" BrowseName="1:PosTcpBcsZ" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6752</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6753</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6860</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6911</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6754</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6752" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6751" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6751</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6753" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6751" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6751</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6754" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6751" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6751</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6755" BrowseName="1:PosTcpWcsA" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6756</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6757</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6861</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6912</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6758</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6756" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6755" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6755</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6757" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6755" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6755</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6758" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6755" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6755</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6759" BrowseName="1:PosTcpWcsB" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6760</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6761</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6863</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6913</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6762</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6760" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6759" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6759</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6761" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6759" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6759</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6762" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6759" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6759</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6763" BrowseName="1:PosTcpWcsC" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6764</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6765</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6864</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6914</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6766</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6764" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6763" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6763</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6765" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6763" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6763</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6766" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6763" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6763</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6767" BrowseName="1:PosTcpWcsX" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6768</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6769</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6866</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6915</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6770</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6768" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6767" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6767</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6769" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6767" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6767</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6770" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6767" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6767</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6771" BrowseName="1:PosTcpWcsY" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6772</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6773</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6867</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6916</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6774</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6772" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6771" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6771</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6773" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6771" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6771</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6774" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6771" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6771</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6775" BrowseName="1:PosTcpWcsZ" ParentNodeId="ns=1;i=5023" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6776</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6777</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6868</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6917</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6778</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6776" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6775" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6775</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6777" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6775" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6775</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6778" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6775" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6775</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6779" BrowseName="1:PosTcpBcsB" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6780</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6781</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6870</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6919</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6783</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6780" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6779" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6779</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6781" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6779" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6779</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6783" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6779" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6779</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6784" BrowseName="1:PosTcpBcsC" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6785</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6786</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6871</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6920</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6787</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6785" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6784" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6784</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6786" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6784" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6784</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6787" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6784" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6784</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6788" BrowseName="1:PosTcpBcsX" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6789</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6790</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6872</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6921</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6791</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6789" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6788" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6788</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6790" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6788" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6788</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6791" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6788" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6788</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6792" BrowseName="1:PosTcpBcsY" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6793</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6794</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6873</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6922</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6795</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6793" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6792" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6792</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6794" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6792" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6792</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6795" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6792" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6792</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6796" BrowseName="1:PosTcpBcsZ" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpBcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian base coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6797</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6798</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6874</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6923</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6799</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6797" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6796" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6796</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6798" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6796" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6796</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6799" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6796" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6796</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6800" BrowseName="1:PosTcpWcsA" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsA</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6801</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6802</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6875</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6924</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6803</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6801" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6800" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6800</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6802" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6800" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6800</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6803" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6800" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6800</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6804" BrowseName="1:PosTcpWcsB" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsB</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6805</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6806</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6876</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6925</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6807</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6805" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6804" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6804</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6806" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6804" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6804</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6807" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6804" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6804</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6808" BrowseName="1:PosTcpWcsC" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsC</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6809</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6810</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6877</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6926</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6811</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6809" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6808" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6808</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6810" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6808" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6808</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6811" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6808" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6808</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6812" BrowseName="1:PosTcpWcsX" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsX</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6813</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6814</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6878</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6927</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6815</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6813" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6812" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6812</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6814" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6812" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6812</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6815" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6812" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6812</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6817" BrowseName="1:PosTcpWcsY" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsY</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6818</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6819</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6879</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6928</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6820</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6818" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6817" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6817</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6819" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6817" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6817</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6820" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6817" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6817</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6821" BrowseName="1:PosTcpWcsZ" ParentNodeId="ns=1;i=5024" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosTcpWcsZ</DisplayName>
    <Description Locale="en">Actual position of the tool center point in machine’s Cartesian workpiece coordinate system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6822</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6823</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6880</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6929</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6824</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6822" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6821" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6821</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6823" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6821" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6821</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6824" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6821" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6821</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6825" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5015" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6826</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6827</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6828</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6930</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6931</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6826" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6825" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6825</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6827" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6825" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6825</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6828" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6825" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6825</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6855" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6071" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6071</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6856" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6677" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6677</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6857" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6681" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6681</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6858" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6691" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6691</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6859" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6704" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6704</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6860" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6751" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6751</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6861" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6755" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6755</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6863" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6759" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6759</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6864" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6763" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6763</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6866" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6767" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6767</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6867" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6771" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6771</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6868" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6775" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6775</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6869" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6141" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6141</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6870" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6779" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6779</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6871" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6784" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6784</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6872" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6788" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6788</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6873" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6792" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6792</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6874" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6796" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6796</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6875" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6800" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6800</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6876" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6804" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6804</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6877" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6808" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6808</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6878" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6812" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6812</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6879" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6817" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6817</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6880" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6821" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6821</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6906" BrowseName="1:EURange" ParentNodeId="ns=1;i=6071" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6071</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6907" BrowseName="1:EURange" ParentNodeId="ns=1;i=6677" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6677</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6908" BrowseName="1:EURange" ParentNodeId="ns=1;i=6681" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6681</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6909" BrowseName="1:EURange" ParentNodeId="ns=1;i=6691" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6691</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6910" BrowseName="1:EURange" ParentNodeId="ns=1;i=6704" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6704</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6911" BrowseName="1:EURange" ParentNodeId="ns=1;i=6751" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6751</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6912" BrowseName="1:EURange" ParentNodeId="ns=1;i=6755" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6755</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6913" BrowseName="1:EURange" ParentNodeId="ns=1;i=6759" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6759</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6914" BrowseName="1:EURange" ParentNodeId="ns=1;i=6763" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6763</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6915" BrowseName="1:EURange" ParentNodeId="ns=1;i=6767" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6767</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6916" BrowseName="1:EURange" ParentNodeId="ns=1;i=6771" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6771</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6917" BrowseName="1:EURange" ParentNodeId="ns=1;i=6775" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6775</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6918" BrowseName="1:EURange" ParentNodeId="ns=1;i=6141" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6141</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6919" BrowseName="1:EURange" ParentNodeId="ns=1;i=6779" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6779</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6920" BrowseName="1:EURange" ParentNodeId="ns=1;i=6784" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6784</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6921" BrowseName="1:EURange" ParentNodeId="ns=1;i=6788" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6788</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6922" BrowseName="1:EURange" ParentNodeId="ns=1;i=6792" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6792</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6923" BrowseName="1:EURange" ParentNodeId="ns=1;i=6796" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6796</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6924" BrowseName="1:EURange" ParentNodeId="ns=1;i=6800" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6800</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6925" BrowseName="1:EURange" ParentNodeId="ns=1;i=6804" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6804</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6926" BrowseName="1:EURange" ParentNodeId="ns=1;i=6808" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6808</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6927" BrowseName="1:EURange" ParentNodeId="ns=1;i=6812" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6812</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6928" BrowseName="1:EURange" ParentNodeId="ns=1;i=6817" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6817</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6929" BrowseName="1:EURange" ParentNodeId="ns=1;i=6821" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6821</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6930" BrowseName="1:EURange" ParentNodeId="ns=1;i=6825" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6825</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6931" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6825" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6825</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6932" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5015" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6933</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6934</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6935</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6936</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5015</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6937</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6933" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6932" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6932</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6934" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6932" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6932</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6935" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6932" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6932</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6936" BrowseName="1:EURange" ParentNodeId="ns=1;i=6932" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6932</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6937" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6932" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6932</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6963" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5020" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6964</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6965</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6966</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6967</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6968</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6964" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6963" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6963</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6965" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6963" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6963</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6966" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6963" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6963</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6967" BrowseName="1:EURange" ParentNodeId="ns=1;i=6963" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6963</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6968" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6963" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6963</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6969" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5020" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6970</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6971</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6972</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6973</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5020</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6974</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6970" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6969" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6969</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6971" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6969" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6969</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6972" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6969" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6969</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6973" BrowseName="1:EURange" ParentNodeId="ns=1;i=6969" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6969</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6974" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6969" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6969</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6975" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5021" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6977</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6978</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6979</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6980</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6981</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6977" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6975" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6975</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6978" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6975" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6975</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6979" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6975" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6975</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6980" BrowseName="1:EURange" ParentNodeId="ns=1;i=6975" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6975</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6981" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6975" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6975</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6982" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5021" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6983</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6984</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6985</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6986</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5021</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6987</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6983" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6982" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6982</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6984" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6982" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6982</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6985" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6982" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6982</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6986" BrowseName="1:EURange" ParentNodeId="ns=1;i=6982" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6982</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6987" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6982" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6982</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6988" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5022" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6989</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6990</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6991</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6992</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6993</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6989" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6988" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6988</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6990" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6988" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6988</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6991" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6988" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6988</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6992" BrowseName="1:EURange" ParentNodeId="ns=1;i=6988" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6988</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6993" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6988" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6988</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6994" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5022" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=6995</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6996</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6997</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=6998</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5022</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=6999</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6995" BrowseName="1:ActPos" ParentNodeId="ns=1;i=6994" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6994</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6996" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=6994" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6994</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6997" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=6994" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6994</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6998" BrowseName="1:EURange" ParentNodeId="ns=1;i=6994" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=6994</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=6999" BrowseName="1:RemDist" ParentNodeId="ns=1;i=6994" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=6994</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7028" BrowseName="1:ActOverride" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOverride</DisplayName>
    <Description Locale="en">Override actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7029</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7029" BrowseName="EURange" ParentNodeId="ns=1;i=7028" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7028</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7030" BrowseName="1:CmdOverride" ParentNodeId="ns=1;i=5025" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOverride</DisplayName>
    <Description Locale="en">Override setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5025</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7031</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7031" BrowseName="EURange" ParentNodeId="ns=1;i=7030" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7030</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7098" BrowseName="1:ActOperationMode" ParentNodeId="ns=1;i=5023" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOperationMode</DisplayName>
    <Description Locale="en">Channel's active mode of operation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7100" BrowseName="1:CmdOperationMode" ParentNodeId="ns=1;i=5023" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOperationMode</DisplayName>
    <Description Locale="en">Channel’s mode of operation setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5023</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7101" BrowseName="1:ActOperationMode" ParentNodeId="ns=1;i=5024" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActOperationMode</DisplayName>
    <Description Locale="en">Channel's active mode of operation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7103" BrowseName="1:CmdOperationMode" ParentNodeId="ns=1;i=5024" DataType="CncOperationMode" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdOperationMode</DisplayName>
    <Description Locale="en">Channel’s mode of operation setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5024</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7120" BrowseName="1:ActStatus" ParentNodeId="ns=1;i=5032" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7121" BrowseName="1:IsReferenced" ParentNodeId="ns=1;i=5032" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7122" BrowseName="1:IsRotational" ParentNodeId="ns=1;i=5032" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7123" BrowseName="1:PosDirect" ParentNodeId="ns=1;i=5032" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7124</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7125</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7126</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7127</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7128</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7124" BrowseName="1:ActPos" ParentNodeId="ns=1;i=7123" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7123</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7125" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=7123" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7123</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7126" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=7123" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7123</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7127" BrowseName="1:EURange" ParentNodeId="ns=1;i=7123" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7123</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7128" BrowseName="1:RemDist" ParentNodeId="ns=1;i=7123" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7123</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7129" BrowseName="1:PosIndirect" ParentNodeId="ns=1;i=5032" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;i=7130</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7131</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7133</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7134</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasComponent">ns=1;i=7135</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7130" BrowseName="1:ActPos" ParentNodeId="ns=1;i=7129" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7129</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7131" BrowseName="1:CmdPos" ParentNodeId="ns=1;i=7129" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7129</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7133" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;i=7129" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7129</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7134" BrowseName="1:EURange" ParentNodeId="ns=1;i=7129" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7129</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7135" BrowseName="1:RemDist" ParentNodeId="ns=1;i=7129" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=7129</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7136" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;i=5032" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7137</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7138</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7137" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7136" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7136</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7138" BrowseName="EURange" ParentNodeId="ns=1;i=7136" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7136</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7139" BrowseName="1:ActChannel" ParentNodeId="ns=1;i=5032" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7140" BrowseName="1:ActLoad" ParentNodeId="ns=1;i=5032" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7141</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7162</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7141" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7140" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7140</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7162" BrowseName="EURange" ParentNodeId="ns=1;i=7140" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7140</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7163" BrowseName="1:ActPower" ParentNodeId="ns=1;i=5032" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7164</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7172</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7164" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7163" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7163</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7172" BrowseName="EURange" ParentNodeId="ns=1;i=7163" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7163</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7175" BrowseName="1:ActTorque" ParentNodeId="ns=1;i=5032" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7176</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7177</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7176" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7175" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7175</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7177" BrowseName="EURange" ParentNodeId="ns=1;i=7175" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7175</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7199" BrowseName="1:CmdTorque" ParentNodeId="ns=1;i=5032" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7200</Reference>
      <Reference ReferenceType="HasProperty">ns=1;i=7201</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7200" BrowseName="EngineeringUnits" ParentNodeId="ns=1;i=7199" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7199</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7201" BrowseName="EURange" ParentNodeId="ns=1;i=7199" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;i=7199</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7202" BrowseName="1:IsInactive" ParentNodeId="ns=1;i=5032" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;i=7203" BrowseName="1:IsVirtual" ParentNodeId="ns=1;i=5032" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;i=5032</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAObject NodeId="ns=1;s=CncInterface.CncAxisList.X" BrowseName="1:X">
    <DisplayName>X</DisplayName>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ActChannel</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ActLoad</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ActPower</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ActStatus</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ActTorque</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.CmdTorque</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=1004</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.IsInactive</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.IsReferenced</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.IsRotational</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.IsVirtual</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.ZeroOffset</Reference>
    </References>
  </UAObject>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActChannel" BrowseName="1:ActChannel" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="NodeId" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActChannel</DisplayName>
    <Description Locale="en">NodeId of the channel object (CncChannelType) that administrates this drive to expose drive’s channel affiliation.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:NodeId xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:Identifier>i=0</uax:Identifier>
      </uax:NodeId>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActLoad" BrowseName="1:ActLoad" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActLoad</DisplayName>
    <Description Locale="en">Drive load actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActLoad.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActLoad.EURange</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActLoad.EURange" BrowseName="EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActLoad" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActLoad</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActLoad.EngineeringUnits" BrowseName="EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActLoad" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActLoad</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20529</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>%</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>percent</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActPower" BrowseName="1:ActPower" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActPower</DisplayName>
    <Description Locale="en">Drive power actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActPower.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActPower.EURange</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActPower.EURange" BrowseName="EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActPower" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActPower</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActPower.EngineeringUnits" BrowseName="EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActPower" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActPower</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5723220</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>W</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>watt</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActStatus" BrowseName="1:ActStatus" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="CncAxisStatus" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActStatus</DisplayName>
    <Description Locale="en">Actual axis state.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
    </References>
    <Value>
      <uax:Int32 xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Int32>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActTorque" BrowseName="1:ActTorque" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ActTorque</DisplayName>
    <Description Locale="en">Drive torque actual value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActTorque.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ActTorque.EURange</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActTorque.EURange" BrowseName="EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActTorque" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActTorque</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ActTorque.EngineeringUnits" BrowseName="EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ActTorque" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ActTorque</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.CmdTorque" BrowseName="1:CmdTorque" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">CmdTorque</DisplayName>
    <Description Locale="en">Drive torque setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.CmdTorque.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.CmdTorque.EURange</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.CmdTorque.EURange" BrowseName="EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.CmdTorque" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.CmdTorque</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=885</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:Range>
            <uax:Low>0</uax:Low>
            <uax:High>0</uax:High>
          </uax:Range>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.CmdTorque.EngineeringUnits" BrowseName="EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.CmdTorque" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.CmdTorque</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>20053</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>N·m</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>newton metre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.IsInactive" BrowseName="1:IsInactive" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsInactive</DisplayName>
    <Description Locale="en">Drive inactive state (true in case of inactive drive, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.IsReferenced" BrowseName="1:IsReferenced" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsReferenced</DisplayName>
    <Description Locale="en">Axis reference state (true in case of successfully refereneced axis, else false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.IsRotational" BrowseName="1:IsRotational" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsRotational</DisplayName>
    <Description Locale="en">Axis type (true in case of rotational axis, in case of linear type or other false).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.IsVirtual" BrowseName="1:IsVirtual" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Boolean" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">IsVirtual</DisplayName>
    <Description Locale="en">Virtual axis (no hardware present; true in case of virtual axis, else fals).</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2365</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
    </References>
    <Value>
      <uax:Boolean xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">false</uax:Boolean>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" BrowseName="1:PosDirect" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosDirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' direct measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosDirect.ActPos</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosDirect.CmdPos</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.PosDirect.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.PosDirect.EURange</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosDirect.RemDist</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect.ActPos" BrowseName="1:ActPos" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect.CmdPos" BrowseName="1:CmdPos" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect.EURange" BrowseName="1:EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect.EngineeringUnits" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect.RemDist" BrowseName="1:RemDist" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosDirect" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosDirect</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" BrowseName="1:PosIndirect" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="CncPositionDataType" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">PosIndirect</DisplayName>
    <Description Locale="en">Position actual value referring to axis' indirect measurement system.</Description>
    <References>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosIndirect.ActPos</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosIndirect.CmdPos</Reference>
      <Reference ReferenceType="HasTypeDefinition">ns=1;i=2001</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.PosIndirect.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.PosIndirect.EURange</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
      <Reference ReferenceType="HasComponent">ns=1;s=CncInterface.CncAxisList.X.PosIndirect.RemDist</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>ns=1;i=5007</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <CncPositionDataType xmlns="http://opcfoundation.org/UA/CNC/Types.xsd">
            <ActPos>0</ActPos>
            <CmdPos>0</CmdPos>
            <RemDist>0</RemDist>
          </CncPositionDataType>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect.ActPos" BrowseName="1:ActPos" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" DataType="Double">
    <DisplayName Locale="en">ActPos</DisplayName>
    <Description Locale="en">Position current value.</Description>
    <References>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect.CmdPos" BrowseName="1:CmdPos" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" DataType="Double">
    <DisplayName Locale="en">CmdPos</DisplayName>
    <Description Locale="en">Position setpoint value.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect.EURange" BrowseName="1:EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" DataType="Range" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect.EngineeringUnits" BrowseName="1:EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" DataType="EUInformation" AccessLevel="3" UserAccessLevel="3">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect.RemDist" BrowseName="1:RemDist" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.PosIndirect" DataType="Double">
    <DisplayName Locale="en">RemDist</DisplayName>
    <Description Locale="en">Remaining distance to go.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=63</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.PosIndirect</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ZeroOffset" BrowseName="1:ZeroOffset" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X" DataType="Double" AccessLevel="3" UserAccessLevel="3">
    <DisplayName Locale="en">ZeroOffset</DisplayName>
    <Description Locale="en">Active axis zero offset.</Description>
    <References>
      <Reference ReferenceType="HasTypeDefinition">i=2368</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ZeroOffset.EngineeringUnits</Reference>
      <Reference ReferenceType="HasProperty">ns=1;s=CncInterface.CncAxisList.X.ZeroOffset.EURange</Reference>
      <Reference ReferenceType="HasComponent" IsForward="false">ns=1;s=CncInterface.CncAxisList.X</Reference>
    </References>
    <Value>
      <uax:Double xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">0</uax:Double>
    </Value>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ZeroOffset.EURange" BrowseName="EURange" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ZeroOffset" DataType="Range">
    <DisplayName>EURange</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ZeroOffset</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
  </UAVariable>
  <UAVariable NodeId="ns=1;s=CncInterface.CncAxisList.X.ZeroOffset.EngineeringUnits" BrowseName="EngineeringUnits" ParentNodeId="ns=1;s=CncInterface.CncAxisList.X.ZeroOffset" DataType="EUInformation">
    <DisplayName>EngineeringUnits</DisplayName>
    <References>
      <Reference ReferenceType="HasProperty" IsForward="false">ns=1;s=CncInterface.CncAxisList.X.ZeroOffset</Reference>
      <Reference ReferenceType="HasTypeDefinition">i=68</Reference>
    </References>
    <Value>
      <uax:ExtensionObject xmlns:uax="http://opcfoundation.org/UA/2008/02/Types.xsd">
        <uax:TypeId>
          <uax:Identifier>i=888</uax:Identifier>
        </uax:TypeId>
        <uax:Body>
          <uax:EUInformation>
            <uax:NamespaceUri>http://www.opcfoundation.org/UA/units/un/cefact</uax:NamespaceUri>
            <uax:UnitId>5066068</uax:UnitId>
            <uax:DisplayName>
              <uax:Text>mm</uax:Text>
            </uax:DisplayName>
            <uax:Description>
              <uax:Text>millimetre</uax:Text>
            </uax:Description>
          </uax:EUInformation>
        </uax:Body>
      </uax:ExtensionObject>
    </Value>
  </UAVariable>
</UANodeSet>
