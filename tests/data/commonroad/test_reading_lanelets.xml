<?xml version="1.0" ?>
<commonRoad affiliation="TU Munich" author="PrinceOfZAM" benchmarkID="ZAM_test_0-1" commonRoadVersion="2018b" date="2018-10-25" source="unittest" tags="urban" timeStepSize="0.1">
  <lanelet id="100">
    <leftBound>
      <point>
        <x>0.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>1.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>2.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>dashed</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>0.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>1.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>2.0</x>
        <y>0.0</y>
      </point>
      <lineMarking>solid</lineMarking>
    </rightBound>
    <successor ref="101"/>
    <adjacentLeft drivingDir="same" ref="103"/>
    <laneletType>highway</laneletType>
    <laneletType>mainCarriageWay</laneletType>
    <userOneWay>vehicle</userOneWay>
    <trafficSignRef ref="201"/>
  </lanelet>
  <lanelet id="101">
    <leftBound>
      <point>
        <x>2.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>3.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>4.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>broad_dashed</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>2.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>3.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>4.0</x>
        <y>0.0</y>
      </point>
      <lineMarking>broad_solid</lineMarking>
    </rightBound>
    <predecessor ref="100"/>
    <successor ref="102"/>
    <adjacentLeft drivingDir="same" ref="104"/>
    <laneletType>urban</laneletType>
    <laneletType>busLane</laneletType>
    <userBidirectional>bus</userBidirectional>
  </lanelet>
  <lanelet id="102">
  <leftBound>
      <point>
        <x>4.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>5.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>6.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>broad_solid</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>4.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>5.0</x>
        <y>0.0</y>
      </point>
      <point>
        <x>6.0</x>
        <y>0.0</y>
      </point>
      <lineMarking>broad_dashed</lineMarking>
    </rightBound>
    <predecessor ref="101"/>
    <adjacentLeft drivingDir="same" ref="105"/>
    <laneletType>urban</laneletType>
    <userBidirectional>vehicle</userBidirectional>
  </lanelet>
  <lanelet id="103">
    <leftBound>
      <point>
        <x>0.0</x>
        <y>4.0</y>
      </point>
      <point>
        <x>1.0</x>
        <y>4.0</y>
      </point>
      <point>
        <x>2.0</x>
        <y>4.0</y>
      </point>
      <lineMarking>broad_solid</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>0.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>1.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>2.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>broad_dashed</lineMarking>
    </rightBound>
    <successor ref="104"/>
    <adjacentRight drivingDir="same" ref="100"/>
    <laneletType>urban</laneletType>
    <userBidirectional>vehicle</userBidirectional>
  </lanelet>
  <lanelet id="104">
    <leftBound>
      <point>
        <x>2.0</x>
        <y>4.0</y>
      </point>
      <point>
        <x>3.0</x>
        <y>4.0</y>
      </point>
      <point>
        <x>4.0</x>
        <y>4.0</y>
      </point>
      <lineMarking>broad_solid</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>2.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>3.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>4.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>broad_dashed</lineMarking>
    </rightBound>
    <predecessor ref="103"/>
    <successor ref="105"/>
    <adjacentRight drivingDir="same" ref="101"/>
    <laneletType>urban</laneletType>
    <userBidirectional>vehicle</userBidirectional>
  </lanelet>
  <lanelet id="105">
    <leftBound>
      <point>
        <x>4.0</x>
        <y>5.0</y>
      </point>
      <point>
        <x>5.0</x>
        <y>4.0</y>
      </point>
      <point>
        <x>6.0</x>
        <y>4.0</y>
      </point>
      <lineMarking>broad_solid</lineMarking>
    </leftBound>
    <rightBound>
      <point>
        <x>4.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>5.0</x>
        <y>2.0</y>
      </point>
      <point>
        <x>6.0</x>
        <y>2.0</y>
      </point>
      <lineMarking>broad_dashed</lineMarking>
    </rightBound>
    <predecessor ref="104"/>
    <adjacentRight drivingDir="same" ref="102"/>
    <laneletType>urban</laneletType>
    <userBidirectional>vehicle</userBidirectional>
  </lanelet>
</commonRoad>
