<additional>
  <tlLogic id="C" type="static" programID="hazard" offset="0">
    <phase duration="50" state="GGGrrrGGGrrr"/>
    <phase duration="3" state="yyyrrryyyrrr"/>
    <phase duration="2" state="rrrrrrrrrrrr"/>
    <phase duration="25" state="rrrGGGrrrGGG"/>
    <phase duration="3" state="rrryyyrrryyy"/>
    <phase duration="2" state="rrrrrrrrrrrr"/>
  </tlLogic>
</additional>
